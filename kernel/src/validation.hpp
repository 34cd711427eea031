#pragma once
// Checks of caller input. Each failure is a pdem::Error (invalid_argument)
// naming the quantity, the allowed range and the value received.

#include <string_view>

#include "pdem/system.hpp"

namespace pdem {

// Throws unless value is finite and within [low, high] (an open bound where
// the corresponding *_open flag is set). Allocates nothing unless it throws:
// the time step calls it.
void require_in_range(std::string_view name, double value, double low, double high, bool low_open = false,
                      bool high_open = false);

void validate_config(const SystemConfig& config);
void validate_particle(const ParticleState& state, const SystemConfig& config, double floor_z);

}  // namespace pdem
