#pragma once
// Results as CSV and JSON with the field names of DESIGN.md, written
// atomically (a temporary name, renamed when complete).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "measurement.hpp"

namespace pdem::damper {

// One sweep point: the grid keys that define it (name -> value) and its result.
struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> grid;
  PointResult result;
};

nlohmann::json point_json(const SweepPoint& point);
// CSV with one header line and one row per point; grid keys come first.
std::string points_csv(const std::vector<SweepPoint>& points);

// Writes content to path via a temporary file in the same folder and a rename.
void write_atomically(const std::string& path, const std::string& content);
// Creates the output folder (and parents); throws std::runtime_error naming it if that fails.
void ensure_folder(const std::string& folder);

}  // namespace pdem::damper
