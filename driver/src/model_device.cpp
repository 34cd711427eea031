// SPDX-License-Identifier: MIT
#include "model_device.hpp"

#include <cmath>
#include <sstream>

#include "damper.hpp"

namespace pdem::damper {

ModelDevice model_device(const Scene& scene, double bed_surface, std::optional<double> clearance) {
  const double particle_mass = static_cast<double>(scene.grains.count) * scene.grain_mass();
  ModelDevice m{{scene.enclosure.mass, scene.enclosure.spring, scene.enclosure.dashpot, scene.drive.amplitude,
                 scene.world.gravity, particle_mass, 0.0},
                std::nan(""),
                ""};
  std::ostringstream source;
  if (clearance) {
    if (!(std::isfinite(*clearance) && *clearance >= 0.0 && *clearance <= scene.enclosure.height))
      throw SceneError("--clearance must be in [0, enclosure.height = " + std::to_string(scene.enclosure.height) +
                       "] m (got " + std::to_string(*clearance) + ")");
    m.device.clearance = *clearance;
    source << "given (--clearance)";
  } else if (scene.grains.count == 0) {
    m.device.clearance = scene.enclosure.height;
    source << "no grains: the clearance does not matter (m_p = 0)";
  } else {
    m.bed_surface = bed_surface;
    m.device.clearance = scene.enclosure.height - bed_surface;
    if (!(m.device.clearance > 0.0))
      throw SceneError("the settled bed (" + std::to_string(bed_surface) + " m) fills the enclosure (height " +
                       std::to_string(scene.enclosure.height) + " m): no clearance for the zero-restitution model");
    source << "L_z - h_bed = " << scene.enclosure.height << " - " << bed_surface
           << " m, h_bed = twice the mean grain-centre height of pdem's settled bed";
  }
  m.clearance_source = source.str();
  return m;
}

ModelDevice model_device(const Scene& scene, std::optional<double> clearance) {
  if (clearance || scene.grains.count == 0) return model_device(scene, std::nan(""), clearance);
  check_settle_budget(scene);
  Damper damper(scene);
  return model_device(scene, damper.settle().bed_surface, clearance);
}

}  // namespace pdem::damper
