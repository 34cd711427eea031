// SPDX-License-Identifier: MIT
#include "scene_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "damper.hpp"
#include "pdem/instruction_set.hpp"
#include "wall_clock.hpp"

namespace pdem::damper {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(const std::vector<double>& values) {
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  double total = 0;
  for (const double x : v) total += x;
  return total / static_cast<double>(v.size());
}

}  // namespace

namespace {

// The most drive steps a repetition, or the warm-up, takes by default: 2e7 particle-steps.
std::int64_t particle_step_cap(const Scene& scene) {
  return static_cast<std::int64_t>(2e7 / static_cast<double>(std::max<std::int64_t>(1, scene.grains.count)));
}

}  // namespace

std::int64_t default_bench_steps(const Scene& scene, std::int64_t steps_per_cycle) {
  return std::max<std::int64_t>(100, std::min(steps_per_cycle, particle_step_cap(scene)));
}

SceneBench bench_scene(const Scene& scene, double frequency, std::int64_t steps, int repetitions) {
  if (steps < 0 || steps > 1000000000) throw SceneError("--steps must be in [0, 1e9] (0: one drive period's, capped)");
  if (repetitions < 1 || repetitions > 1000) throw SceneError("--repetitions must be in [1, 1000]");
  check_point_budget(scene, frequency);
  SceneBench b;
  b.frequency = frequency;
  const auto settle_start = std::chrono::steady_clock::now();
  const double settle_cpu = cpu_seconds();
  Damper damper(scene);
  const SettleResult settle = damper.settle();
  b.settle_wall_s = seconds_since(settle_start);
  b.settle_cpu_s = cpu_seconds() - settle_cpu;
  b.settle_time = settle.time;
  b.settled = settle.settled;
  damper.start_drive(frequency);
  b.dt = damper.dt();
  if (steps == 0) steps = default_bench_steps(scene, damper.steps_per_cycle());
  // Past the drive's start-up (the bed launched from rest costs more a step
  // than the stationary state): three drive periods, within the cap.
  b.warmup_steps = std::max<std::int64_t>(10, std::min(3 * damper.steps_per_cycle(), particle_step_cap(scene)));
  const double total = static_cast<double>(b.warmup_steps) + static_cast<double>(steps) * repetitions;
  if (!(total <= static_cast<double>(scene.run.max_steps))) {
    std::ostringstream s;
    s << "pdem bench would run " << total << " drive steps, more than run.max_steps = " << scene.run.max_steps
      << ": lower --steps or --repetitions";
    throw SceneError(s.str());
  }
  // run.max_wall_time holds within a repetition too (--steps 1e9 runs for hours): the clock is read every
  // 4096 steps, some 10 ms of steps, a cost of one part in 1e5.
  auto run_steps = [&](std::int64_t count) {
    for (std::int64_t k = 0; k < count; ++k) {
      damper.step();
      if ((k & 4095) == 4095) check_wall_time(scene.run.max_wall_time, "lower --steps or --repetitions");
    }
  };
  run_steps(b.warmup_steps);
  System& grains = damper.grains();
  const InstructionSet set = grains.instruction_set();
  b.instruction_set = instruction_set_name(set);
  b.kernel_threads = scene.run.kernel_threads;
  for (int r = 0; r < repetitions; ++r) {
    check_wall_time(scene.run.max_wall_time);
    BenchRepetition rep;
    rep.steps = steps;
    const std::size_t builds = grains.neighbor_list_builds();
    const double build_s = grains.neighbor_list_build_seconds();
    const double cpu = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    run_steps(steps);
    rep.wall_s = seconds_since(start);
    rep.cpu_s = cpu_seconds() - cpu;
    rep.list_builds = static_cast<std::int64_t>(grains.neighbor_list_builds() - builds);
    rep.list_build_s = grains.neighbor_list_build_seconds() - build_s;
    b.repetitions.push_back(rep);
  }
  return b;
}

nlohmann::json bench_benchmarks(const Scene& scene, const SceneBench& b) {
  const std::string name = "damper/" + scene.drive.mode + "/" + b.instruction_set + "/" +
                           (scene.run.ledger ? "ledger" : "noledger");
  const double grains = static_cast<double>(scene.grains.count);
  const int repetitions = static_cast<int>(b.repetitions.size());
  nlohmann::json list = nlohmann::json::array();
  // Google Benchmark's fields first, then pdem's counters, per entry.
  auto entry = [&](const std::string& run_name, int family, const char* run_type, std::int64_t iterations,
                   double real_time, double cpu_time, const char* unit) {
    return nlohmann::json{{"name", run_name},
                          {"family_index", family},
                          {"per_family_instance_index", 0},
                          {"run_name", run_name},
                          {"run_type", run_type},
                          {"repetitions", run_type == std::string("aggregate") ? repetitions : 1},
                          {"threads", 1},
                          {"iterations", iterations},
                          {"real_time", real_time},
                          {"cpu_time", cpu_time},
                          {"time_unit", unit}};
  };
  std::vector<double> real, cpu, builds, share;
  for (int r = 0; r < repetitions; ++r) {
    const BenchRepetition& rep = b.repetitions[r];
    const double steps = static_cast<double>(rep.steps);
    nlohmann::json e = entry(name + "/drive", 0, "iteration", rep.steps, 1e9 * rep.wall_s / steps,
                             1e9 * rep.cpu_s / steps, "ns");
    e["repetitions"] = repetitions;
    e["repetition_index"] = r;
    e["items_per_second"] = grains * steps / rep.wall_s;
    e["grains"] = grains;
    e["kernel_threads"] = b.kernel_threads;
    e["dt"] = b.dt;
    e["time_per_particle_step_ns"] = grains > 0 ? 1e9 * rep.wall_s / (steps * grains) : 0.0;
    e["list_builds"] = static_cast<double>(rep.list_builds);
    e["list_build_share"] = rep.list_build_s / rep.wall_s;
    list.push_back(e);
    real.push_back(1e9 * rep.wall_s / steps), cpu.push_back(1e9 * rep.cpu_s / steps);
    builds.push_back(static_cast<double>(rep.list_builds)), share.push_back(rep.list_build_s / rep.wall_s);
  }
  for (const auto& [aggregate, of] : {std::pair{"median", &median}, std::pair{"mean", &mean}}) {
    const double real_time = (*of)(real);
    nlohmann::json e = entry(name + "/drive_" + aggregate, 0, "aggregate", repetitions, real_time, (*of)(cpu), "ns");
    e["run_name"] = name + "/drive";
    e["aggregate_name"] = aggregate;
    e["aggregate_unit"] = "time";
    e["items_per_second"] = grains * 1e9 / real_time;
    e["grains"] = grains;
    e["time_per_particle_step_ns"] = grains > 0 ? real_time / grains : 0.0;
    e["list_builds"] = (*of)(builds);
    e["list_build_share"] = (*of)(share);
    list.push_back(e);
  }
  std::int64_t total_builds = 0;
  double build_s = 0;
  for (const BenchRepetition& rep : b.repetitions) total_builds += rep.list_builds, build_s += rep.list_build_s;
  if (total_builds > 0) {
    // Wall-clock time only: the builds are timed inside the steps, not apart in CPU time.
    const double per_build = 1e6 * build_s / static_cast<double>(total_builds);
    nlohmann::json e = entry(name + "/list_build", 1, "iteration", total_builds, per_build, per_build, "us");
    e["grains"] = grains;
    list.push_back(e);
  }
  nlohmann::json e = entry(name + "/settle", 2, "iteration", 1, b.settle_wall_s, b.settle_cpu_s, "s");
  e["grains"] = grains;
  e["settle_time"] = b.settle_time;
  e["settled"] = b.settled ? 1.0 : 0.0;
  list.push_back(e);
  return list;
}

}  // namespace pdem::damper
