#pragma once
// Checks of caller input. Each failure is a pdem::Error (invalid_argument)
// naming the quantity, the allowed range and the value received.

#include <string>

#include "pdem/system.hpp"

namespace pdem {

// Throws unless value is finite and within [low, high] (an open bound where
// the corresponding *_open flag is set).
void require_in_range(const std::string& name, double value, double low, double high, bool low_open = false,
                      bool high_open = false);

void validate_config(const SystemConfig& config);
void validate_particle(const ParticleState& state, const SystemConfig& config, double floor_z);

}  // namespace pdem
