// SPDX-License-Identifier: MIT
#pragma once
// The resonance search (resonance.hpp) run on a scene: on the DEM damper
// (each point a stationary measurement from one settled bed, the batches of
// new points in parallel) or on the zero-restitution model of the same
// device, with every evaluated point kept for the output.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "damper.hpp"
#include "measurement.hpp"
#include "model_device.hpp"
#include "resonance.hpp"
#include "scene.hpp"
#include "zero_restitution.hpp"

namespace pdem::damper {

enum class ResponseModel { dem, zero_restitution };

struct ResonanceOptions {
  ResponseModel model = ResponseModel::dem;
  std::optional<double> f_low, f_high;  // Hz; default: 0.8 f_n(M + m_p) to 1.2 f_n(M)
  double tolerance = 0.02;              // Hz
  int grid_points = 0;                  // the bracketing grid; 0: 9 for the DEM, 81 for the model
  std::optional<double> clearance;      // zero-restitution: m; default L_z - h_bed
  int threads = 0;                      // 0: all cores
};

struct SceneResonance {
  ResonanceResult search;
  // The stationary fields of every evaluated point, in the order of
  // search.points: DEM points or model points, by the model searched.
  std::vector<PointResult> dem_points;
  std::vector<ZeroRestitutionPoint> model_points;
  std::optional<ModelDevice> model_device;  // zero-restitution only
};

// Called after each evaluated point with its frequency and response.
using ResonanceProgress = std::function<void(const ResonanceSample&)>;

// Throws SceneError for a tolerance or grid outside their ranges.
void check_resonance_options(const ResonanceOptions& options);

// Throws SceneError / pdem::Error for bad input.
SceneResonance scene_resonance(const Scene& scene, const ResonanceOptions& options,
                               const ResonanceProgress& progress = {});

// f_r, z_r, z_r_std (the uncertainty of z at f_r: its standard error, for
// the DEM at least half of run.tolerance times z), f_r_uncertainty,
// resolved, noise_limited, the stationary fields of the point at f_r, and
// `points` (every evaluated point's fields, by frequency).
nlohmann::json resonance_json(const SceneResonance& r);

}  // namespace pdem::damper
