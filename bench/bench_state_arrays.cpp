// SPDX-License-Identifier: MIT
// What a host pays to hand pdem its grains and take back the results, against
// one step, on the dense bed of bench_bed (N = 1e3, 1e4, 1e5; one thread,
// the widest kernel, the ledger on): the whole-array calls in id order, a
// host's cycle of setting the state and getting the forces (the evaluation
// included), contacts() with each contact's forces and rates, and
// set_particle over every grain (O(N) in all since it stopped rescanning).
// perf/results/state-arrays-*.md has the ratios.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "lattice_bed.hpp"
#include "pdem/system.hpp"

namespace {

using namespace pdem::bench;

pdem::System make_bed(std::int64_t count) {
  pdem::SystemConfig config;
  const std::int64_t side = lattice_side(count);
  config.walls = pdem::box_wall_list(lattice_box(side, pitch));
  config.gravity = 0.0;
  pdem::System bed(config);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> speed(-1e-3, 1e-3);
  std::vector<pdem::ParticleState> grains(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < count; ++k) {
    grains[k].radius = 0.5 * diameter;
    grains[k].position = lattice_site(k, side, pitch, 1e-6, rng);
    grains[k].velocity = {speed(rng), speed(rng), speed(rng)};
  }
  bed.add_particles(grains);
  for (int warm = 0; warm < 20; ++warm) bed.step(5e-7);
  return bed;
}

enum class Call { step, get_positions, set_positions, get_forces, host_cycle, contacts, set_particle_each };

void state_arrays(benchmark::State& state) {
  const std::int64_t count = state.range(0);
  const auto call = static_cast<Call>(state.range(1));
  pdem::System bed = make_bed(count);
  const auto n = static_cast<std::size_t>(count);
  std::vector<double> x(3 * n), v(3 * n), f(3 * n);
  bed.get_positions(x), bed.get_velocities(v);
  std::vector<pdem::Contact> contacts;
  std::vector<pdem::ParticleState> grains;
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(n); ++id) grains.push_back(bed.particle(id));
  bed.evaluate_forces();
  for (auto _ : state) {
    switch (call) {
      case Call::step: bed.step(5e-7); break;
      case Call::get_positions: bed.get_positions(x); break;
      case Call::set_positions: bed.set_positions(x); break;
      case Call::get_forces: bed.get_forces(f); break;  // forces current: the copy alone
      case Call::host_cycle:  // the state set (so the forces are stale), then the forces evaluated and read
        bed.set_positions(x), bed.set_velocities(v), bed.get_forces(f);
        break;
      case Call::contacts: bed.contacts(contacts); break;  // into a buffer reused, as a host asking each step
      case Call::set_particle_each:
        for (std::int32_t id = 0; id < static_cast<std::int32_t>(n); ++id) bed.set_particle(id, grains[id]);
        break;
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * count);
  state.counters["list_builds"] = static_cast<double>(bed.neighbor_list_builds());
}

const bool registered = [] {
  const char* names[] = {"step", "get_positions", "set_positions", "get_forces", "host_cycle", "contacts",
                         "set_particle_each"};
  for (const std::int64_t count : {1000, 10000, 100000})
    for (int call = 0; call < 7; ++call)
      benchmark::RegisterBenchmark((std::string("state/") + names[call] + "/N:" + std::to_string(count)).c_str(),
                                   state_arrays)
          ->Args({count, call})
          ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
