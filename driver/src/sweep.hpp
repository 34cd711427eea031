// SPDX-License-Identifier: MIT
#pragma once
// Sweeps: a list of drive frequencies times cases of scene keys (a grid of
// every combination, crossed with axes zipped together). The grains are
// settled once per case. Every frequency starts from a copy of that settled
// bed, the points in parallel (OpenMP); or, in a continued sweep, from where
// the case's previous frequency left the damper, the cases in parallel. A
// sweep can be split into interleaved shards that compute their points
// exactly as the whole sweep (a continued one cannot).

#include <functional>
#include <string>
#include <vector>

#include "measurement.hpp"
#include "output.hpp"
#include "scene.hpp"

namespace pdem::damper {

struct GridAxis {
  std::string key;                  // section.key
  std::vector<std::string> values;  // as written on the command line
};

// One case of a sweep: the scene keys that define it (SweepPoint::grid) and
// the scene they give.
struct SweepCase {
  std::vector<std::pair<std::string, std::string>> keys;
  Scene scene;
};

// The K-th of N interleaved shares of a sweep's points: point k (0-based, in
// the unsharded sweep's order) belongs to share k % N + 1.
struct Shard {
  std::size_t index = 1;  // K, 1 <= K <= N
  std::size_t count = 1;  // N
  bool holds(std::size_t point) const { return point % count == index - 1; }
};

// "a:b:step" (inclusive of b within round-off) or "v1,v2,..."; throws SceneError.
std::vector<double> parse_list(const std::string& text, const std::string& what);
// "section.key=v1,v2,..." given to option (--grid or --zip); throws SceneError.
GridAxis parse_grid(const std::string& text, const std::string& option = "--grid");
// "K/N" with 1 <= K <= N; throws SceneError.
Shard parse_shard(const std::string& text);

// The cases: every combination of the grid axes (the first varies slowest),
// each crossed with the zip axes, whose values (equal counts) go together
// and vary fastest. A case's keys are the grid keys, then the zip keys, each
// in the order given. Every scene is built and checked here, so bad input
// fails before any work. Throws SceneError (zip axes of unequal lengths, a
// key given twice, a bad value, grains that do not fit).
std::vector<SweepCase> sweep_cases(const Scene& base, const std::vector<GridAxis>& grid,
                                   const std::vector<GridAxis>& zip);

// meta.sweep of a sweep's JSON: the frequencies, the --grid and --zip axes,
// and per case its keys as written and its grains (grains_json). pdem merge
// rebuilds the points' keys from it.
nlohmann::json sweep_meta(const std::vector<double>& frequencies, const std::vector<GridAxis>& grid,
                          const std::vector<GridAxis>& zip, const std::vector<SweepCase>& cases);

// Called after each finished point: (points done, the run's points in all, the point).
using PointReport = std::function<void(std::size_t, std::size_t, const SweepPoint&)>;

// The shard's points, in index order: point k is case k / F at frequency
// k % F (F frequencies). Only the cases that hold one of them are settled.
// threads = 0: all cores. A point whose run fails (an instability, in its
// case's settling or its own drive) comes back with SweepPoint::error set
// and the others are measured; bad input, run.max_wall_time and any other
// error end the sweep with an exception that names the point. With
// start = DriveStart::continued each case's frequencies run in the order
// given, each from the state the one before left (after a failed point,
// from the settled bed again); refused with a shard.
std::vector<SweepPoint> run_sweep(const std::vector<SweepCase>& cases, const std::vector<double>& frequencies,
                                  int threads, const Shard& shard = {}, const PointReport& report = {},
                                  DriveStart start = DriveStart::settled);

}  // namespace pdem::damper
