#pragma once
// The zero-restitution model's points as JSON and CSV, with the field names
// of DESIGN.md ("pdem model zero-restitution --json").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "zero_restitution.hpp"

namespace pdem::damper {

nlohmann::json model_point_json(const ZeroRestitutionPoint& point);
std::string model_points_csv(const std::vector<ZeroRestitutionPoint>& points);

}  // namespace pdem::damper
