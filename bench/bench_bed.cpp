// A dense bed: N grains on a simple cubic lattice compressed so that each
// touches its six lattice neighbours (overlap 0.1 % of the diameter), with
// small random displacements and velocities; no gravity, walls around. One
// time step; N as the benchmark argument. This measures the contact kernel
// at about six contacts per grain, like a settled bed (5.4).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "pdem/system.hpp"

namespace {

pdem::System dense_bed(std::int64_t count, pdem::InstructionSet set, bool ledger) {
  const double d = 0.006, pitch = 0.999 * d;
  const auto side = static_cast<std::int64_t>(std::ceil(std::cbrt(static_cast<double>(count))));
  pdem::SystemConfig config;
  config.box = {side * pitch + 0.001 * d, side * pitch + 0.001 * d, side * pitch + 0.001 * d};
  config.gravity = 0.0;
  config.instruction_set = set;
  config.ledger = ledger;
  pdem::System system(config);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-1e-6, 1e-6);
  for (std::int64_t k = 0; k < count; ++k) {
    pdem::ParticleState p;
    p.radius = 0.5 * d;
    p.position = {(static_cast<double>(k % side) + 0.5) * pitch + jitter(rng),
                  (static_cast<double>((k / side) % side) + 0.5) * pitch + jitter(rng),
                  (static_cast<double>(k / (side * side)) + 0.5) * pitch + jitter(rng)};
    p.velocity = {1e-3 * jitter(rng) * 1e6, 1e-3 * jitter(rng) * 1e6, 1e-3 * jitter(rng) * 1e6};
    system.add_particle(p);
  }
  return system;
}

void bed_step(benchmark::State& state) {
  const std::int64_t count = state.range(0);
  pdem::System bed = dense_bed(count, static_cast<pdem::InstructionSet>(state.range(1)), true);
  const double dt = 5e-7;
  for (int warm = 0; warm < 20; ++warm) bed.step(dt);
  for (auto _ : state) bed.step(dt);
  const double contacts = static_cast<double>(bed.contacts().size());
  state.counters["contacts_per_grain"] = 2.0 * contacts / static_cast<double>(count);
  state.counters["time_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(count),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["isa"] = static_cast<double>(bed.instruction_set());
}
BENCHMARK(bed_step)->ArgNames({"N", "isa"})->ArgsProduct({{1000, 10000, 100000}, {1, 2, 3}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
