#include "sweep.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <omp.h>
#include <sstream>

#include "damper.hpp"
#include "measurement.hpp"

namespace pdem::damper {

std::vector<double> parse_list(const std::string& text, const std::string& what) {
  auto number = [&](const std::string& item) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw SceneError(what + " must be a list a:b:step or v1,v2,... of numbers (got '" + text + "')");
    return v;
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ':');) parts.push_back(number(item));
    if (parts.size() != 3 || !(parts[2] > 0) || parts[1] < parts[0])
      throw SceneError(what + " range a:b:step needs a <= b and step > 0 (got '" + text + "')");
    const auto count = static_cast<long>(std::floor((parts[1] - parts[0]) / parts[2] * (1 + 1e-12))) + 1;
    if (count > 100000) throw SceneError(what + " range '" + text + "' has more than 100000 values");
    for (long k = 0; k < count; ++k) values.push_back(parts[0] + static_cast<double>(k) * parts[2]);
  } else {
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');) values.push_back(number(item));
  }
  if (values.empty()) throw SceneError(what + " is empty");
  return values;
}

GridAxis parse_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SceneError("--grid expects section.key=v1,v2,... (got '" + text + "')");
  GridAxis axis{text.substr(0, eq), {}};
  std::stringstream s(text.substr(eq + 1));
  for (std::string item; std::getline(s, item, ',');) axis.values.push_back(item);
  return axis;
}

std::vector<SweepPoint> run_sweep(const Scene& base, const std::vector<double>& frequencies,
                                  const std::vector<GridAxis>& grid, int threads, const PointReport& report) {
  for (const double f : frequencies)
    if (!(f > 0.0) || f > 10000.0) throw SceneError("drive frequency must be in (0, 10000] Hz (got " + std::to_string(f) + ")");
  // The grid's combinations, each checked now.
  std::vector<std::vector<std::pair<std::string, std::string>>> combinations{{}};
  for (const GridAxis& axis : grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& partial : combinations)
      for (const std::string& value : axis.values) {
        auto extended = partial;
        extended.emplace_back(axis.key, value);
        next.push_back(extended);
      }
    combinations = next;
  }
  std::vector<Scene> scenes;
  for (const auto& combination : combinations) {
    Scene s = base;
    for (const auto& [key, value] : combination) apply_override(s, key + "=" + value);
    Damper check(s);  // fails here, before any run, if the grains do not fit
    scenes.push_back(s);
  }

  if (threads > 0) omp_set_num_threads(threads);
  std::vector<Damper> settled;
  settled.reserve(scenes.size());
  for (const Scene& s : scenes) settled.emplace_back(s);
  std::vector<SettleResult> settle_results(scenes.size());
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t c = 0; c < scenes.size(); ++c) {
    try {
      settle_results[c] = settled[c].settle();
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);

  const std::size_t total = scenes.size() * frequencies.size();
  std::vector<SweepPoint> points(total);
  std::size_t done = 0;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t k = 0; k < total; ++k) {
    try {
      const std::size_t c = k / frequencies.size();
      const auto started = std::chrono::steady_clock::now();
      Damper damper = settled[c];
      PointResult r = measure_stationary(damper, frequencies[k % frequencies.size()]);
      r.bed_height = settle_results[c].bed_height;
      r.settled = settle_results[c].settled;
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      points[k] = {combinations[c], r};
#pragma omp critical
      {
        ++done;
        if (report) report(done, total, points[k]);
      }
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return points;
}

}  // namespace pdem::damper
