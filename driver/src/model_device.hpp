// SPDX-License-Identifier: MIT
#pragma once
// The zero-restitution model's device taken from a scene (docs/paper.md, The
// reference models): M, K, C, A and g as in the DEM, m_p = N m, and the clearance either
// given or the height left above pdem's own settled bed, G = L_z - h_bed.

#include <optional>
#include <string>

#include "scene.hpp"
#include "zero_restitution.hpp"

namespace pdem::damper {

struct ModelDevice {
  ZeroRestitutionDevice device;
  double bed_surface;                // m, h_bed of the settled bed (NaN when the clearance was given or N = 0)
  std::string clearance_source;      // how the clearance was chosen, for the output's meta
};

// Settles the scene's grains (as `pdem run` does) unless the clearance is
// given; throws SceneError if the clearance is negative, beyond L_z, or the
// bed fills the box.
ModelDevice model_device(const Scene& scene, std::optional<double> clearance);

// The same with the settled bed's surface already known (sweeps settle once per case).
ModelDevice model_device(const Scene& scene, double bed_surface, std::optional<double> clearance);

}  // namespace pdem::damper
