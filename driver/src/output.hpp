// SPDX-License-Identifier: MIT
#pragma once
// Results as CSV and JSON with the field names of DESIGN.md (written by
// output_folder.hpp).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "measurement.hpp"

namespace pdem::damper {

// One sweep point: the scene keys that define its case, as (key, value as
// written) in the order the sweep gives them (the --grid keys, then the --zip
// keys), its result, and its position in the unsharded sweep.
struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> grid;
  PointResult result;
  std::size_t index = 0;
  // Empty for a measured point; for a point whose run failed (an
  // instability), why, and then result holds only f.
  std::string error;
};

// meta.schema_version of every JSON document: raised when a field changes
// meaning or goes away (a new field does not raise it).
inline constexpr int output_schema_version = 2;

nlohmann::json point_json(const SweepPoint& point);
// Every scene key's value as the run used it, {"section": {"key": value}}:
// the scene file and overrides resolved (run.dt 0 as "auto").
nlohmann::json resolved_scene_json(const Scene& scene);
// The grains a scene resolves to (Scene::grain_diameter and the rest) and
// the k_n rule, for the outputs' meta.
nlohmann::json grains_json(const Scene& scene);
// The index and result of a point_json object (its keys are not read back:
// JSON numbers do not keep the text they were written as); throws
// nlohmann::json::exception for a missing or mistyped field.
SweepPoint point_from_json(const nlohmann::json& j);
// CSV with one header line and one row per point: the index, the keys of
// SweepPoint::grid in their order, then the result fields.
std::string points_csv(const std::vector<SweepPoint>& points);
// The per-cycle series of one point (pdem run's cycles.csv): every cycle
// run, numbered from 1, transient included; the measured ones are the last
// measured_cycles.
std::string cycles_csv(const PointResult& point);

}  // namespace pdem::damper
