// SPDX-License-Identifier: MIT
#pragma once
// Checks of caller input. Each failure is a pdem::Error (invalid_argument)
// naming the quantity, the allowed range and the value received.

#include <string>
#include <string_view>

#include "pdem/system.hpp"
#include "pdem/walls_now.hpp"

namespace pdem {

// Throws unless value is finite and within [low, high] (an open bound where
// the corresponding *_open flag is set). Allocates nothing unless it throws:
// the time step calls it.
void require_in_range(std::string_view name, double value, double low, double high, bool low_open = false,
                      bool high_open = false);

void validate_config(const SystemConfig& config);
// The walls and the periods: each wall's normal finite and non-zero, its
// point and velocity finite, at most max_walls of them; each period finite
// and non-negative; every wall parallel to every periodic axis; z periodic
// only without gravity.
void validate_boundaries(const SystemConfig& config);
void validate_frame(std::string_view name, const WallFrame& frame);
// "wall 4 (floor; inward normal (0, 0, 1))", for messages.
std::string wall_text(const SystemConfig& config, std::size_t wall);
// A grain's state, its centre in front of every wall (`walls` as the passes
// see them now) and small enough for the periods.
void validate_particle(const ParticleState& state, const SystemConfig& config, const WallNow* walls);

}  // namespace pdem
