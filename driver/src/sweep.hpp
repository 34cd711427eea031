#pragma once
// Sweeps: a list of drive frequencies times a grid of scene keys. Independent
// points run in parallel (OpenMP); the grains are settled once per grid
// combination and every frequency starts from a copy of that settled bed.

#include <functional>
#include <string>
#include <vector>

#include "output.hpp"
#include "scene.hpp"

namespace pdem::damper {

struct GridAxis {
  std::string key;                  // section.key
  std::vector<std::string> values;  // as written on the command line
};

// "a:b:step" (inclusive of b within round-off) or "v1,v2,..."; throws SceneError.
std::vector<double> parse_list(const std::string& text, const std::string& what);
// "section.key=v1,v2,..."; throws SceneError.
GridAxis parse_grid(const std::string& text);

// Called after each finished point: (points done, points in all, the point).
using PointReport = std::function<void(std::size_t, std::size_t, const SweepPoint&)>;

// Every scene of the grid is built and checked before anything runs, so bad
// input fails before any work. threads = 0: all cores.
std::vector<SweepPoint> run_sweep(const Scene& base, const std::vector<double>& frequencies,
                                  const std::vector<GridAxis>& grid, int threads, const PointReport& report = {});

}  // namespace pdem::damper
