// SPDX-License-Identifier: MIT
// One time step of the paper's damper (N = 250, L_z = 0.12255 m, driven at
// 15 Hz): spring mode (the paper's device, near its stationary state) and
// prescribed mode (the box shaken at 4.5 mm: gas-like), each with all
// features and the ledger ("ledger"), with gamma_t = 0 ("ledger_no_tangential")
// and with the ledger off ("noledger"); for the scalar kernel and the
// widest vector kernel. Names: damper/MODE/ISA/VARIANT, e.g.
// damper/spring/avx512/ledger. Items are particle-steps.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "damper.hpp"
#include "pdem/instruction_set.hpp"

namespace {

enum Variant { all_features = 0, no_tangential = 1, no_ledger = 2 };
const char* const variant_names[] = {"ledger", "ledger_no_tangential", "noledger"};

pdem::damper::Scene scene_of(const std::string& mode, Variant variant, pdem::InstructionSet set) {
  pdem::damper::Scene scene;
  scene.drive.mode = mode;
  if (variant == no_tangential) scene.contact.gamma_t = 0.0;
  if (variant == no_ledger) scene.run.ledger = false;
  scene.run.instruction_set = pdem::instruction_set_name(set);
  return scene;
}

// The damper of a benchmark, settled and driven for three cycles (past the
// start-up transient of the bed) once per process: Google Benchmark calls a
// benchmark several times, and each call steps a copy of it.
const pdem::damper::Damper& driven(const std::string& mode, Variant variant, pdem::InstructionSet set) {
  static std::map<std::tuple<std::string, int, int>, std::unique_ptr<pdem::damper::Damper>> prepared;
  auto& slot = prepared[{mode, variant, static_cast<int>(set)}];
  if (!slot) {
    slot = std::make_unique<pdem::damper::Damper>(scene_of(mode, variant, set));
    slot->settle();
    slot->start_drive(15.0);
    for (std::int64_t k = 0; k < 3 * slot->steps_per_cycle(); ++k) slot->step();
  }
  return *slot;
}

void damper_step(benchmark::State& state, const std::string& mode, Variant variant, pdem::InstructionSet set) {
  pdem::damper::Damper damper = driven(mode, variant, set);
  const pdem::ContactLawCounts law_before = damper.grains().contact_law_counts();
  for (auto _ : state) damper.step();
  const pdem::ContactLawCounts law_after = damper.grains().contact_law_counts();
  const auto law_evaluations = static_cast<double>(law_after.evaluations - law_before.evaluations);
  const auto law_contacts = static_cast<double>(law_after.contacts - law_before.contacts);
  const auto grains = damper.scene().grains.count;
  state.SetItemsProcessed(state.iterations() * grains);
  // Per step, over the timed steps: the contact law's evaluations and the
  // contacts they served (grain-grain, both sides, and grain-wall), and the
  // share of their lanes that held a contact. The counts depend on the part of
  // the drive cycle that the timed steps cover.
  state.counters["law_evaluations"] = law_evaluations / static_cast<double>(state.iterations());
  state.counters["law_contacts"] = law_contacts / static_cast<double>(state.iterations());
  if (law_evaluations > 0)
    state.counters["law_lane_fill"] =
        law_contacts / (law_evaluations * pdem::instruction_set_lanes(damper.grains().instruction_set()));
  state.counters["time_per_particle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(grains),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(damper.grains().contacts().size());
  state.counters["list_entries_per_grain"] =
      static_cast<double>(damper.grains().neighbor_list_entries()) / static_cast<double>(grains);
  // Listed entries over stored ones: the share of vector lanes that hold a neighbour.
  state.counters["list_lane_fill"] = static_cast<double>(damper.grains().neighbor_list_entries()) /
                                     static_cast<double>(damper.grains().neighbor_list_stored_entries());
  state.counters["list_builds"] = static_cast<double>(damper.grains().neighbor_list_builds());
  state.SetLabel(std::string(pdem::instruction_set_name(damper.grains().instruction_set())));
}

const bool damper_step_registered = [] {
  // The scalar kernel and the widest this processor has (without a vector instruction set, the scalar once).
  std::vector<pdem::InstructionSet> sets{pdem::InstructionSet::scalar};
  if (pdem::detect_instruction_set() != pdem::InstructionSet::scalar) sets.push_back(pdem::detect_instruction_set());
  for (const char* mode : {"spring", "prescribed"})
    for (const Variant variant : {all_features, no_tangential, no_ledger})
      for (const pdem::InstructionSet set : sets) {
        const std::string name =
            std::string("damper/") + mode + "/" + pdem::instruction_set_name(set) + "/" + variant_names[variant];
        benchmark::RegisterBenchmark(name.c_str(), damper_step, std::string(mode), variant, set)
            ->Unit(benchmark::kMicrosecond);
      }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
