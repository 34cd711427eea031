// SPDX-License-Identifier: MIT
#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <omp.h>
#include <sstream>
#include <string_view>

#include "damper.hpp"
#include "measurement.hpp"
#include "parallel_for.hpp"
#include "pdem/error.hpp"
#include "wall_clock.hpp"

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
      throw SceneError(what + " must be a list a:b:step or v1,v2,... of numbers (got '" + text.substr(0, 64) + "')");
    return v;
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ':');) parts.push_back(number(item));
    if (parts.size() != 3)
      throw SceneError(what + " range is a:b:step, three numbers (got '" + text.substr(0, 64) + "')");
    if (!(parts[2] > 0) || parts[1] < parts[0])
      throw SceneError(what + " range a:b:step needs a <= b and step > 0 (got '" + text.substr(0, 64) + "')");
    // Counted in floating point first: a tiny step gives more values than a long holds.
    const double steps = std::floor((parts[1] - parts[0]) / parts[2] * (1 + 1e-12));
    if (!(steps < 100000)) throw SceneError(what + " range '" + text.substr(0, 64) + "' has more than 100000 values");
    const auto count = static_cast<long>(steps) + 1;
    for (long k = 0; k < count; ++k) values.push_back(parts[0] + static_cast<double>(k) * parts[2]);
  } else {
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');) values.push_back(number(item));
  }
  if (values.empty()) throw SceneError(what + " is empty");
  return values;
}

GridAxis parse_grid(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SceneError(option + " expects section.key=v1,v2,... (got '" + text.substr(0, 64) + "')");
  GridAxis axis{text.substr(0, eq), {}};
  std::stringstream s(text.substr(eq + 1));
  for (std::string item; std::getline(s, item, ',');) axis.values.push_back(item);
  // getline drops a trailing empty item: "1," would be one value.
  const bool empty_item = text.back() == ',' ||
                          std::any_of(axis.values.begin(), axis.values.end(), [](const std::string& v) { return v.empty(); });
  if (empty_item)
    throw SceneError(option + " " + axis.key + ": a value is empty (got '" + text.substr(0, 64) + "')");
  return axis;
}

Shard parse_shard(const std::string& text) {
  // 0 for anything but a whole number that fits (no sign, no spaces).
  auto whole = [](std::string_view part) {
    std::size_t v = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), v);
    return error == std::errc{} && end == part.data() + part.size() ? v : 0;
  };
  const auto slash = text.find('/');
  const std::size_t index = slash == std::string::npos ? 0 : whole(std::string_view(text).substr(0, slash));
  const std::size_t count = slash == std::string::npos ? 0 : whole(std::string_view(text).substr(slash + 1));
  if (index < 1 || count < 1 || index > count)
    throw SceneError("--shard expects K/N with whole numbers 1 <= K <= N (got '" + text.substr(0, 64) + "')");
  return {index, count};
}

std::vector<SweepCase> sweep_cases(const Scene& base, const std::vector<GridAxis>& grid,
                                   const std::vector<GridAxis>& zip) {
  // A key given twice would set one scene key two ways in one case.
  std::vector<std::pair<std::string, std::string>> seen;  // key, option
  for (const auto& [axes, option] : {std::pair{&grid, "--grid"}, std::pair{&zip, "--zip"}})
    for (const GridAxis& axis : *axes) {
      for (const auto& [key, first] : seen)
        if (key == axis.key)
          throw SceneError("scene key " + key + " is given twice (" + first + " and " + option +
                           "): give each key once");
      seen.emplace_back(axis.key, option);
    }
  for (const GridAxis& axis : zip)
    if (axis.values.size() != zip.front().values.size())
      throw SceneError("--zip axes must have equal lengths: " + zip.front().key + " has " +
                       std::to_string(zip.front().values.size()) + " values, " + axis.key + " has " +
                       std::to_string(axis.values.size()));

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
  if (!zip.empty()) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& partial : combinations)
      for (std::size_t i = 0; i < zip.front().values.size(); ++i) {
        auto extended = partial;
        for (const GridAxis& axis : zip) extended.emplace_back(axis.key, axis.values[i]);
        next.push_back(extended);
      }
    combinations = next;
  }
  std::vector<SweepCase> cases;
  for (const auto& combination : combinations) {
    Scene s = base;
    for (const auto& [key, value] : combination) apply_override(s, key + "=" + value);
    Damper check(s);  // fails here, before any run, if the grains do not fit
    cases.push_back({combination, s});
  }
  return cases;
}

nlohmann::json sweep_meta(const std::vector<double>& frequencies, const std::vector<GridAxis>& grid,
                          const std::vector<GridAxis>& zip, const std::vector<SweepCase>& cases) {
  auto axes = [](const std::vector<GridAxis>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const GridAxis& axis : list) out.push_back({{"key", axis.key}, {"values", axis.values}});
    return out;
  };
  nlohmann::json case_list = nlohmann::json::array();
  for (const SweepCase& c : cases) case_list.push_back({{"keys", c.keys}, {"grains_resolved", grains_json(c.scene)}});
  return {{"frequencies", frequencies}, {"grid", axes(grid)}, {"zip", axes(zip)}, {"cases", case_list}};
}

namespace {

// "sweep point K (f = F Hz, key = value, ...): ", to prefix a point's messages.
std::string point_name(const SweepCase& c, std::size_t index, double f) {
  std::ostringstream where;
  where << "sweep point " << index << " (f = " << f << " Hz";
  for (const auto& [key, value] : c.keys) where << ", " << key << " = " << value;
  where << "): ";
  return where.str();
}

// What a point's failure does to the sweep. A failed run (an instability
// or an allocation the kernel refused) fails that point alone: its message
// is returned and the other points go on. Anything else (bad input, the
// wall-time limit, an error in pdem itself) ends the sweep: rethrown, its
// message prefixed with the point, of the same kind.
std::string point_failure(std::exception_ptr failure, const std::string& name) {
  try {
    std::rethrow_exception(failure);
  } catch (const WallTimeExceeded&) {
    throw;
  } catch (const SceneError& e) {
    throw SceneError(name + e.what());
  } catch (const pdem::Error& e) {
    if (e.kind() == ErrorKind::invalid_argument) throw pdem::Error(e.kind(), name + e.what());
    return name + e.what();
  } catch (const std::exception& e) {
    throw std::runtime_error(name + e.what());
  }
}

}  // namespace

std::vector<SweepPoint> run_sweep(const std::vector<SweepCase>& cases, const std::vector<double>& frequencies,
                                  int threads, const Shard& shard, const PointReport& report, DriveStart start) {
  for (const double f : frequencies)
    if (!(f > 0.0) || f > 10000.0) throw SceneError("drive frequency must be in (0, 10000] Hz (got " + std::to_string(f) + ")");
  if (start == DriveStart::continued && shard.count != 1)
    throw SceneError("a continued sweep (--continue) cannot be sharded: its points depend on each other");
  // The shard's points and the cases they fall in. A settled bed depends on
  // its scene alone, so each shard settles its cases as the whole sweep does.
  std::vector<std::size_t> indices, needed;
  for (std::size_t k = 0; k < cases.size() * frequencies.size(); ++k)
    if (shard.holds(k)) {
      indices.push_back(k);
      if (needed.empty() || needed.back() != k / frequencies.size()) needed.push_back(k / frequencies.size());
    }

  omp_set_num_threads(worker_threads(threads));
  std::vector<Damper> settled;
  settled.reserve(needed.size());
  for (const std::size_t c : needed) settled.emplace_back(cases[c].scene);
  std::vector<SettleResult> settle_results(needed.size());
  std::vector<std::exception_ptr> settle_failures(needed.size());
#pragma omp parallel for schedule(dynamic)
  for (std::size_t n = 0; n < needed.size(); ++n) {
    try {
      settle_results[n] = settled[n].settle();
    } catch (...) {
      settle_failures[n] = std::current_exception();
    }
  }

  const std::size_t total = indices.size();
  std::vector<SweepPoint> points(total);
  std::size_t done = 0;
  std::exception_ptr fatal;
  std::atomic<bool> stopping{false};  // after a fatal error the points not yet started are not run
  // Point i on `damper` (a copy of its case's settled bed, or where the
  // previous frequency left it); false where it failed. Nothing may leave
  // the parallel regions below: whatever is not a point's own failure is
  // kept in `fatal` and rethrown after them.
  auto settled_slot = [&](std::size_t i) {  // of point i's case in `settled`
    const std::size_t c = indices[i] / frequencies.size();
    return static_cast<std::size_t>(std::lower_bound(needed.begin(), needed.end(), c) - needed.begin());
  };
  auto run = [&](std::size_t i, Damper& damper, DriveStart drive_start) {
    const std::size_t k = indices[i], c = k / frequencies.size(), n = settled_slot(i);
    const double f = frequencies[k % frequencies.size()];
    bool measured = false;
    try {
      SweepPoint& point = points[i];
      point = {cases[c].keys, {}, k, {}};
      try {
        if (settle_failures[n]) std::rethrow_exception(settle_failures[n]);
        point.result = measure_stationary(damper, f, {}, drive_start);
        point.result.bed_height = settle_results[n].bed_height;
        point.result.bed_surface = settle_results[n].bed_surface;
        point.result.settled = settle_results[n].settled;
        measured = true;
      } catch (...) {
        point.result = PointResult{};
        point.result.f = f;
        point.error = point_failure(std::current_exception(), point_name(cases[c], k, f));
      }
#pragma omp critical
      {
        ++done;
        if (report) report(done, total, point);
      }
    } catch (...) {
      stopping = true;
#pragma omp critical
      if (!fatal) fatal = std::current_exception();
    }
    return measured;
  };
  if (start == DriveStart::settled) {
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < total; ++i) {
      if (stopping) continue;
      Damper damper = settled[settled_slot(i)];
      run(i, damper, DriveStart::settled);
    }
  } else {
    // One chain per case, the cases in parallel: each frequency starts where
    // the one before it ended; after a failed point the next starts again
    // from the settled bed.
    const std::size_t chain = frequencies.size();
#pragma omp parallel for schedule(dynamic)
    for (std::size_t n = 0; n < needed.size(); ++n) {
      Damper damper = settled[n];
      DriveStart next = DriveStart::settled;
      for (std::size_t i = n * chain; i < (n + 1) * chain && !stopping; ++i) {
        if (next == DriveStart::settled && i > n * chain) damper = settled[n];
        next = run(i, damper, next) ? DriveStart::continued : DriveStart::settled;
      }
    }
  }
  if (fatal) std::rethrow_exception(fatal);
  return points;
}

}  // namespace pdem::damper
