// SPDX-License-Identifier: MIT
#pragma once
// The reference models' points as JSON and CSV, with the field names of
// DESIGN.md ("pdem model zero-restitution --json", "pdem model sdof --json").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene.hpp"
#include "zero_restitution.hpp"

namespace pdem::damper {

nlohmann::json model_point_json(const ZeroRestitutionPoint& point);
std::string model_points_csv(const std::vector<ZeroRestitutionPoint>& points);
// The scene's enclosure alone (M) and with the grains' mass added (M + m_p),
// exact, at each frequency: natural_frequency_empty,
// natural_frequency_mass_corrected, and points of f, ratio_empty,
// z_amp_empty, ratio_mass_corrected, z_amp_mass_corrected.
nlohmann::json sdof_json(const Scene& scene, const std::vector<double>& frequencies);
std::string sdof_csv(const nlohmann::json& sdof);

}  // namespace pdem::damper
