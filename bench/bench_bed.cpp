// SPDX-License-Identifier: MIT
// A dense bed: N grains on a simple cubic lattice compressed so that each
// touches its six lattice neighbours (overlap 0.1 % of the diameter), with
// small random displacements and velocities; no gravity, walls around. One
// time step with the paper's contact law and the ledger, N from 1e3 to 1e6;
// for each kernel, and for 1 and 2 threads. About six contacts per grain,
// like a settled bed (5.4). Also the neighbour-list build alone, and grains
// in free flight (no contacts) for the step's cost beyond its contacts.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

#include "lattice_bed.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/system.hpp"

namespace {

using pdem::bench::diameter;
using pdem::bench::lattice_box;
using pdem::bench::lattice_side;
using pdem::bench::lattice_site;
using pdem::bench::pitch;

void bed_step(benchmark::State& state) {
  const std::int64_t count = state.range(0);
  if (!pdem::instruction_set_supported(static_cast<pdem::InstructionSet>(state.range(1)))) {
    state.SkipWithError("instruction set not supported by this processor");
    return;
  }
  pdem::SystemConfig config;
  const std::int64_t side = lattice_side(count);
  config.walls = pdem::box_wall_list(lattice_box(side, pitch));
  config.gravity = 0.0;
  config.instruction_set = static_cast<pdem::InstructionSet>(state.range(1));
  config.threads = static_cast<int>(state.range(2));
  pdem::System bed(config);
  bed.reserve(static_cast<std::size_t>(count));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> speed(-1e-3, 1e-3);
  for (std::int64_t k = 0; k < count; ++k) {
    pdem::ParticleState p;
    p.radius = 0.5 * diameter;
    p.position = lattice_site(k, side, pitch, 1e-6, rng);
    p.velocity = {speed(rng), speed(rng), speed(rng)};
    bed.add_particle(p);
  }
  const double dt = 5e-7;
  for (int warm = 0; warm < 20; ++warm) bed.step(dt);
  const pdem::ContactLawCounts law_before = bed.contact_law_counts();
  for (auto _ : state) bed.step(dt);
  const pdem::ContactLawCounts law_after = bed.contact_law_counts();
  // The share of the contact law's vector lanes that held a contact, over the timed steps.
  if (law_after.evaluations > law_before.evaluations)
    state.counters["law_lane_fill"] = static_cast<double>(law_after.contacts - law_before.contacts) /
                                      (static_cast<double>(law_after.evaluations - law_before.evaluations) *
                                       pdem::instruction_set_lanes(bed.instruction_set()));
  const auto n = static_cast<double>(count);
  state.counters["contacts_per_grain"] = 2.0 * static_cast<double>(bed.contacts().size()) / n;
  state.counters["list_lane_fill"] = static_cast<double>(bed.neighbor_list_entries()) /
                                     static_cast<double>(bed.neighbor_list_stored_entries());
  state.counters["bytes_per_grain"] = static_cast<double>(bed.memory_bytes()) / n;
  state.counters["time_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(bed.contacts().size()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(pdem::instruction_set_name(bed.instruction_set())));
}
// Instruction sets: 1 scalar, 2 avx2, 3 avx512 (an unsupported one is
// skipped). The bed relaxes as it is stepped (its contacts per grain change),
// so every kernel, thread count and build times the same number of steps
// from the same start: a count left to the timer would time different states
// in different runs. About 0.15 to 0.3 s of AVX-512 steps at each N.
const bool bed_step_registered = [] {
  const std::int64_t steps[][2] = {{1000, 5000}, {10000, 500}, {100000, 50}, {1000000, 5}};
  auto add = [](std::int64_t count, std::int64_t set, std::int64_t threads, std::int64_t iterations) {
    benchmark::RegisterBenchmark("bed_step", bed_step)
        ->ArgNames({"N", "isa", "threads"})
        ->Args({count, set, threads})
        ->Iterations(iterations)
        ->Unit(benchmark::kMillisecond);
  };
  for (std::int64_t set = 1; set <= 3; ++set)
    for (const auto& n : steps) add(n[0], set, 1, n[1]);
  for (std::int64_t set : {1, 3}) add(100000, set, 2, 50);
  return true;
}();

// N grains that touch nothing (three diameters apart, zero gravity, no list
// entries): what a step costs beyond its contacts, for the widest vector
// kernel with every feature and the ledger. At N = 250 this is the floor
// under the damper step's cost.
void free_flight_step(benchmark::State& state) {
  const std::int64_t count = state.range(0);
  pdem::SystemConfig config;
  const std::int64_t side = lattice_side(count);
  const double spacing = 3.0 * diameter;
  config.walls = pdem::box_wall_list(lattice_box(side, spacing));
  config.gravity = 0.0;
  pdem::System gas(config);
  gas.reserve(static_cast<std::size_t>(count));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> speed(-1e-3, 1e-3);
  for (std::int64_t k = 0; k < count; ++k) {
    pdem::ParticleState p;
    p.radius = 0.5 * diameter;
    p.position = lattice_site(k, side, spacing, 0.0, rng);
    p.velocity = {speed(rng), speed(rng), speed(rng)};
    p.angular_velocity = {1e3 * speed(rng), 0.0, 0.0};
    gas.add_particle(p);
  }
  const double dt = 1e-6;
  for (int warm = 0; warm < 20; ++warm) gas.step(dt);
  for (auto _ : state) gas.step(dt);
  state.counters["list_entries_per_grain"] =
      static_cast<double>(gas.neighbor_list_entries()) / static_cast<double>(count);
  state.counters["time_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(count),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::string(pdem::instruction_set_name(gas.instruction_set())));
}
BENCHMARK(free_flight_step)->ArgName("N")->Arg(250)->Arg(100000)->Unit(benchmark::kMicrosecond);

void neighbor_list_build(benchmark::State& state) {
  const std::int64_t count = state.range(0);
  const std::int64_t side = lattice_side(count);
  pdem::ParticleArrays particles;
  particles.resize(static_cast<std::size_t>(count));
  std::mt19937_64 rng(2);
  for (std::int64_t k = 0; k < count; ++k) {
    const pdem::Vec3<double> r = lattice_site(k, side, pitch, 1e-6, rng);
    particles.x[k] = r.x, particles.y[k] = r.y, particles.z[k] = r.z;
    particles.radius[k] = 0.5 * diameter;
    particles.id[k] = static_cast<std::int32_t>(k);
  }
  pdem::NeighborList list;
  for (auto _ : state) list.build(particles, pdem::Periodicity{}, 0.1 * diameter);
  state.counters["time_per_grain"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(count),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["entries_per_grain"] = static_cast<double>(list.pair_count()) / static_cast<double>(count);
}
BENCHMARK(neighbor_list_build)->ArgName("N")->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
