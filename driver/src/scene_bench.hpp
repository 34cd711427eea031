// SPDX-License-Identifier: MIT
#pragma once
// pdem bench: what a scene's time steps cost, measured apart: the settling,
// the drive's steps and, within them, the neighbour-list builds; written in
// Google Benchmark's JSON format so that its tools (compare.py) and a
// user's own scripts read pdem's numbers like any benchmark's.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene.hpp"

namespace pdem::damper {

struct BenchRepetition {
  std::int64_t steps = 0;
  double wall_s = 0, cpu_s = 0;  // the steps' wall-clock and process CPU time
  std::int64_t list_builds = 0;  // neighbour-list builds during the steps
  double list_build_s = 0;       // their wall-clock time
};

struct SceneBench {
  double frequency = 0, dt = 0;
  double settle_wall_s = 0, settle_cpu_s = 0;  // building and settling the bed
  double settle_time = 0;                      // s of simulated settling
  bool settled = false;
  std::int64_t warmup_steps = 0;  // drive steps run, untimed, before the first repetition
  std::string instruction_set;
  int kernel_threads = 1;
  std::vector<BenchRepetition> repetitions;
};

// Drive steps a repetition times when none are asked for: one drive
// period's, at most 2e7 particle-steps (about a second of the vector kernel),
// at least 100.
std::int64_t default_bench_steps(const Scene& scene, std::int64_t steps_per_cycle);

// Builds and settles the scene's damper, starts the drive at `frequency`,
// runs three drive periods untimed (at most 2e7 particle-steps, at least 10
// steps), then times `repetitions` runs of `steps` drive steps (0:
// default_bench_steps).
SceneBench bench_scene(const Scene& scene, double frequency, std::int64_t steps, int repetitions);

// Google Benchmark's "benchmarks" array: per repetition an iteration entry
// NAME/drive (iterations = steps, times per step in ns, items_per_second in
// particle-steps), their median and mean, NAME/list_build (time per build,
// over all repetitions; absent without a build) and NAME/settle (one
// iteration, s). NAME is damper/MODE/ISA/ledger or damper/MODE/ISA/noledger.
nlohmann::json bench_benchmarks(const Scene& scene, const SceneBench& bench);

}  // namespace pdem::damper
