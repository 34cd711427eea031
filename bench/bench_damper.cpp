// One time step of the paper's damper (N = 250, L_z = 0.12255 m, driven at
// 15 Hz): spring mode (the paper's device, near its stationary state) and
// prescribed mode (the box shaken at 4.5 mm: gas-like), each with all
// features and the ledger, with gamma_t = 0, and with the ledger off; for
// the scalar kernel and the widest vector kernel.
#include <benchmark/benchmark.h>

#include <string>

#include "damper.hpp"
#include "pdem/instruction_set.hpp"

namespace {

enum Variant { all_features = 0, no_tangential = 1, no_ledger = 2 };

void damper_step(benchmark::State& state) {
  pdem::damper::Scene scene;
  scene.drive.mode = state.range(0) == 0 ? "spring" : "prescribed";
  if (state.range(1) == no_tangential) scene.contact.gamma_t = 0.0;
  if (state.range(1) == no_ledger) scene.run.ledger = false;
  scene.run.instruction_set = state.range(2) == 0 ? "scalar" : "automatic";
  pdem::damper::Damper damper(scene);
  damper.settle();
  damper.start_drive(15.0);
  // Three drive cycles first: past the start-up transient of the bed.
  for (std::int64_t k = 0; k < 3 * damper.steps_per_cycle(); ++k) damper.step();
  const pdem::ContactLawCounts law_before = damper.grains().contact_law_counts();
  for (auto _ : state) damper.step();
  const pdem::ContactLawCounts law_after = damper.grains().contact_law_counts();
  const auto law_evaluations = static_cast<double>(law_after.evaluations - law_before.evaluations);
  const auto law_contacts = static_cast<double>(law_after.contacts - law_before.contacts);
  // Per step, over the timed steps: the contact law's evaluations and the
  // contacts they served (grain-grain, both sides, and grain-wall), and the
  // share of their lanes that held a contact. The counts depend on the part of
  // the drive cycle that the timed steps cover.
  state.counters["law_evaluations"] = law_evaluations / static_cast<double>(state.iterations());
  state.counters["law_contacts"] = law_contacts / static_cast<double>(state.iterations());
  if (law_evaluations > 0)
    state.counters["law_lane_fill"] =
        law_contacts / (law_evaluations * pdem::instruction_set_lanes(damper.grains().instruction_set()));
  const double grains = static_cast<double>(scene.grains.count);
  state.counters["time_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * grains, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(damper.grains().contacts().size());
  state.counters["list_entries_per_grain"] =
      static_cast<double>(damper.grains().neighbor_list_entries()) / static_cast<double>(scene.grains.count);
  // Listed entries over stored ones: the share of vector lanes that hold a neighbour.
  state.counters["list_lane_fill"] = static_cast<double>(damper.grains().neighbor_list_entries()) /
                                     static_cast<double>(damper.grains().neighbor_list_stored_entries());
  state.counters["list_builds"] = static_cast<double>(damper.grains().neighbor_list_builds());
  state.SetLabel(std::string(pdem::instruction_set_name(damper.grains().instruction_set())));
}
BENCHMARK(damper_step)
    ->ArgNames({"prescribed", "variant", "vector"})
    ->ArgsProduct({{0, 1}, {all_features, no_tangential, no_ledger}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
