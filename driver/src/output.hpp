#pragma once
// Results as CSV and JSON with the field names of DESIGN.md, written
// atomically (a temporary name, renamed when complete).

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
};

nlohmann::json point_json(const SweepPoint& point);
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

// Writes content to path via a temporary file in the same folder and a rename.
void write_atomically(const std::string& path, const std::string& content);
// Creates the output folder (and parents); throws std::runtime_error naming it if that fails.
void ensure_folder(const std::string& folder);

}  // namespace pdem::damper
