// SPDX-License-Identifier: MIT
#pragma once
// Closed forms of the purely elastic Hertz collision (docs/physics.md, The contact law),
// used to choose and to check the time step.

#include <cmath>

namespace pdem {

// 2 (5/4)^{2/5} (2/5) B(2/5, 1/2)
inline constexpr double hertz_duration_constant = 3.2181;

// Contact duration of an elastic Hertz collision of effective mass m_eff at impact speed v0.
inline double hertz_contact_time(double effective_mass, double kn, double impact_speed) {
  return hertz_duration_constant * std::pow(effective_mass / kn, 0.4) * std::pow(impact_speed, -0.2);
}

// Maximum overlap of the same collision.
inline double hertz_max_overlap(double effective_mass, double kn, double impact_speed) {
  return std::pow(1.25 * effective_mass * impact_speed * impact_speed / kn, 0.4);
}

}  // namespace pdem
