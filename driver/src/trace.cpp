// SPDX-License-Identifier: MIT
#include "trace.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

#include "csv_header.hpp"
#include "damper.hpp"
#include "measurement.hpp"
#include "wall_clock.hpp"

namespace pdem::damper {

Trace record_trace(const Scene& scene, double frequency, int cycles, int samples_per_cycle,
                   const std::function<void(Damper&)>& observer, std::int64_t every_frame) {
  if (cycles < 1 || cycles > 1000) throw SceneError("--cycles must be in [1, 1000]");
  check_point_budget(scene, frequency);
  Damper damper(scene);
  damper.settle();
  const PointResult stationary = measure_stationary(damper, frequency);
  Trace trace{frequency, static_cast<double>(stationary.cycles), stationary.converged, {}};
  const std::int64_t every = std::max<std::int64_t>(1, damper.steps_per_cycle() / samples_per_cycle);
  const std::int64_t steps = static_cast<std::int64_t>(cycles) * damper.steps_per_cycle();
  System& grains = damper.grains();
  const double start = damper.time();
  if (observer) {
    observer(damper);
    damper.observe_steps(observer, every_frame);
  }
  for (std::int64_t k = 0; k <= steps; ++k) {
    if (k > 0) damper.step();
    if (k % damper.steps_per_cycle() == 0) check_wall_time(scene.run.max_wall_time);
    if (k % every != 0) continue;
    TraceSample s{};
    s.t = damper.time() - start;
    s.base = damper.base_height();
    s.floor = damper.enclosure_height();
    s.ceiling = s.floor + scene.enclosure.height;
    double top = -std::numeric_limits<double>::infinity(), bottom = -top, moment = 0.0, mass = 0.0;
    for (std::int32_t id = 0; id < static_cast<std::int32_t>(grains.size()); ++id) {
      const ParticleState p = grains.particle(id);
      top = std::max(top, p.position.z);
      bottom = std::min(bottom, p.position.z);
      moment += p.mass * p.position.z;
      mass += p.mass;
    }
    s.grain_top = grains.size() ? top : std::nan("");
    s.grain_bottom = grains.size() ? bottom : std::nan("");
    s.grain_centre_of_mass = grains.size() ? moment / mass : std::nan("");
    trace.samples.push_back(s);
  }
  return trace;
}

std::string trace_csv(const Trace& trace) {
  std::ostringstream s;
  s << csv_header({"t", "base", "floor", "ceiling", "grain_top", "grain_bottom", "grain_centre_of_mass"});
  char line[256];
  for (const TraceSample& x : trace.samples) {
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", x.t, x.base, x.floor, x.ceiling,
                  x.grain_top, x.grain_bottom, x.grain_centre_of_mass);
    s << line;
  }
  return s.str();
}

nlohmann::json trace_json(const Trace& trace) {
  nlohmann::json columns;
  for (const char* name : {"t", "base", "floor", "ceiling", "grain_top", "grain_bottom", "grain_centre_of_mass"})
    columns[name] = nlohmann::json::array();
  for (const TraceSample& s : trace.samples) {
    columns["t"].push_back(s.t), columns["base"].push_back(s.base), columns["floor"].push_back(s.floor);
    columns["ceiling"].push_back(s.ceiling), columns["grain_top"].push_back(s.grain_top);
    columns["grain_bottom"].push_back(s.grain_bottom);
    columns["grain_centre_of_mass"].push_back(s.grain_centre_of_mass);
  }
  return {{"f", trace.f},
          {"converged", trace.converged},
          {"transient_cycles", trace.transient_cycles},
          {"samples", columns}};
}

}  // namespace pdem::damper
