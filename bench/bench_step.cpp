// One time step of the paper's box (N = 250) shaken at 4.5 mm and 15 Hz
// (prescribed floor motion), with the scalar reference kernel, ledger on and off.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "pdem/system.hpp"
#include "random_grains.hpp"

namespace {

void shaken_box_step(benchmark::State& state) {
  pdem::SystemConfig config;  // the paper's box and contact law
  config.ledger = state.range(0) != 0;
  config.instruction_set = static_cast<pdem::InstructionSet>(state.range(1));
  pdem::System system(config);
  pdem::testing::add_random_grains(system, 250, 0.003, 9.08e-4, 1.05, 0.3, 50.0, 1);
  const double dt = 1e-6, amplitude = 0.0045, omega = 2 * std::numbers::pi * 15.0;
  long k = 0;
  auto advance = [&] {
    ++k;
    system.step(dt, amplitude * (std::cos(omega * k * dt) - 1.0), -amplitude * omega * std::sin(omega * k * dt));
  };
  for (int warm = 0; warm < 50000; ++warm) advance();  // past the initial fall: grains on a moving floor
  for (auto _ : state) advance();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 250.0, benchmark::Counter::kIsRate);
  state.counters["time_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 250.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(shaken_box_step)->ArgNames({"ledger", "isa"})->ArgsProduct({{1, 0}, {1, 2, 3}});

}  // namespace

BENCHMARK_MAIN();
