// SPDX-License-Identifier: MIT
#include "resonance_run.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <omp.h>

#include "model_output.hpp"
#include "parallel_for.hpp"
#include "output.hpp"
#include "sdof.hpp"

namespace pdem::damper {
namespace {

ResonanceSettings settings_for(const Scene& scene, const ResonanceOptions& o) {
  ResonanceSettings s;
  const double grains = static_cast<double>(scene.grains.count) * scene.grain_mass();
  s.f_low = o.f_low.value_or(0.8 * sdof_natural_frequency(scene.enclosure.mass + grains, scene.enclosure.spring));
  s.f_high = o.f_high.value_or(1.2 * sdof_natural_frequency(scene.enclosure.mass, scene.enclosure.spring));
  s.tolerance = o.tolerance;
  // The model is cheap and its response has narrow peaks at the edges of
  // aperiodic bands: a fine grid first. A DEM point costs seconds.
  s.grid_points = o.grid_points > 0 ? o.grid_points : (o.model == ResponseModel::dem ? 9 : 81);
  s.max_points = s.grid_points + (o.model == ResponseModel::dem ? 30 : 300);
  return s;
}

}  // namespace

void check_resonance_options(const ResonanceOptions& o) {
  if (!(std::isfinite(o.tolerance) && o.tolerance > 0.0 && o.tolerance <= 100.0))
    throw SceneError("--df must be in (0, 100] Hz (got " + std::to_string(o.tolerance) + ")");
  if (o.grid_points != 0 && (o.grid_points < 3 || o.grid_points > 1000))
    throw SceneError("--grid-points must be in [3, 1000] (got " + std::to_string(o.grid_points) + ")");
}

SceneResonance scene_resonance(const Scene& scene, const ResonanceOptions& o, const ResonanceProgress& progress) {
  check_resonance_options(o);
  const ResonanceSettings settings = settings_for(scene, o);
  omp_set_num_threads(worker_threads(o.threads));
  SceneResonance r;
  auto report = [&](const ResonanceSample& s) {
    if (progress) progress(s);
  };
  if (o.model == ResponseModel::zero_restitution) {
    r.model_device = model_device(scene, o.clearance);
    const ZeroRestitutionDevice device = r.model_device->device;
    r.search = find_resonance(
        [&](const std::vector<double>& f) {
          std::vector<ZeroRestitutionPoint> points(f.size());
          parallel_for(f.size(), [&](std::size_t k) { points[k] = solve_zero_restitution(device, f[k]); });
          std::vector<ResonanceSample> samples;
          for (const auto& p : points) {
            r.model_points.push_back(p);
            samples.push_back({p.f, p.z_amp, 0.0});
            report(samples.back());
          }
          return samples;
        },
        settings);
    return r;
  }
  // The range's lowest frequency takes the most steps a cycle: its budget
  // is checked before the bed is settled (each point checks its own).
  check_point_budget(scene, settings.f_low);
  Damper settled(scene);
  const SettleResult settle = settled.settle();
  r.search = find_resonance(
      [&](const std::vector<double>& f) {
        std::vector<PointResult> points(f.size());
        parallel_for(f.size(), [&](std::size_t k) { points[k] = measure_from_settled(settled, settle, f[k]); });
        std::vector<ResonanceSample> samples;
        for (const auto& p : points) {
          r.dem_points.push_back(p);
          // The point's correlation-corrected standard error and the
          // transient it reports left in its mean.
          const double error = std::hypot(p.z_amp_sem, p.z_amp_transient);
          samples.push_back({p.f, p.z_amp, error});
          report(samples.back());
        }
        return samples;
      },
      settings);
  return r;
}

nlohmann::json resonance_json(const SceneResonance& r) {
  const ResonanceResult& s = r.search;
  // Every evaluated point's fields, by frequency; the last evaluated is at f_r.
  std::vector<std::size_t> order(s.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.points[a].f < s.points[b].f; });
  auto fields = [&](std::size_t k) {
    if (r.model_device) return model_point_json(r.model_points[k]);
    nlohmann::json point = point_json(SweepPoint{{}, r.dem_points[k], 0, {}});
    point.erase("index");  // a sweep's numbering, meaningless here
    point.erase("error");  // a search's point does not fail alone: a failure ends the search
    return point;
  };
  nlohmann::json points = nlohmann::json::array();
  for (const std::size_t k : order) points.push_back(fields(k));
  std::size_t at_f_r = 0;
  for (std::size_t k = 0; k < s.points.size(); ++k)
    if (std::fabs(s.points[k].f - s.f_r) < std::fabs(s.points[at_f_r].f - s.f_r)) at_f_r = k;
  nlohmann::json j = fields(at_f_r);
  j["f_r"] = s.f_r;
  j["z_r"] = s.z_r;
  j["z_r_std"] = s.z_r_error;
  if (!r.model_device) {
    // The grains' dissipation at resonance, whose uncertainty is the point's
    // own and what f_r's uncertainty moves it by: the slope of E_grains
    // over frequency, least squares through the (up to) five evaluated
    // points nearest f_r.
    std::vector<std::size_t> near(order);
    std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) {
      return std::fabs(s.points[a].f - s.f_r) < std::fabs(s.points[b].f - s.f_r);
    });
    near.resize(std::min<std::size_t>(near.size(), 5));
    double f_mean = 0, e_mean = 0;
    for (const std::size_t k : near) f_mean += s.points[k].f, e_mean += r.dem_points[k].E_grains;
    f_mean /= static_cast<double>(near.size()), e_mean /= static_cast<double>(near.size());
    double sff = 0, sfe = 0;
    for (const std::size_t k : near) {
      sff += std::pow(s.points[k].f - f_mean, 2);
      sfe += (s.points[k].f - f_mean) * (r.dem_points[k].E_grains - e_mean);
    }
    const double slope = sff > 0.0 ? sfe / sff : 0.0;
    const PointResult& at = r.dem_points[at_f_r];
    const double moved = std::isfinite(s.f_r_uncertainty) ? slope * s.f_r_uncertainty : std::nan("");
    j["E_grains_r"] = at.E_grains;
    j["E_grains_r_std"] = std::isfinite(moved) ? nlohmann::json(std::hypot(at.E_grains_sem, moved)) : nlohmann::json(nullptr);
  }
  j["f_r_uncertainty"] = std::isfinite(s.f_r_uncertainty) ? nlohmann::json(s.f_r_uncertainty) : nlohmann::json(nullptr);
  j["resolved"] = s.resolved;
  j["noise_limited"] = s.noise_limited;
  j["evaluations"] = s.points.size();
  j["points"] = points;
  if (r.model_device) {
    j["clearance"] = r.model_device->device.clearance;
    j["clearance_source"] = r.model_device->clearance_source;
  }
  return j;
}

}  // namespace pdem::damper
