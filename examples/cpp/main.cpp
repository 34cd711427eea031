// SPDX-License-Identifier: MIT
// An outside C++ program against the installed pdem::kernel. Two grains
// collide head-on at 1 m/s without damping: they must come apart at 1 m/s
// (restitution 1 to 1e-6) and the ledger must close; the whole-array state
// must read into and write from Eigen's N x 3 row-major maps; a bad mass
// must be refused with a pdem::Error. Exit code 0 on success.
#include <pdem/eigen.hpp>
#include <pdem/error.hpp>
#include <pdem/system.hpp>

#include <cmath>
#include <cstdio>

int main() {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.1, 0.1, 0.1});
  config.gravity = 0.0;
  config.contact.gamma_n = config.contact.gamma_t = 0.0;
  pdem::System system(config);
  pdem::ParticleState a, b;
  a.position = {0.05, 0.05, 0.053};
  b.position = {0.05, 0.05, 0.047};
  system.add_particle(a);
  system.add_particle(b);
  // The velocities from an Eigen array, in id order.
  pdem::Rows3 velocities(2, 3);
  velocities << 0.0, 0.0, -0.5, 0.0, 0.0, 0.5;
  pdem::set_velocities(system, velocities);
  for (int k = 0; k < 2000; ++k) system.step(1e-7);
  const pdem::Rows3 v = pdem::velocities(system), x = pdem::positions(system);
  const double separation_speed = v(0, 2) - v(1, 2);
  const bool maps_agree = x(1, 2) == system.particle(1).position.z && v(0, 2) == system.particle(0).velocity.z;
  const double residual = std::fabs(system.ledger().residual());
  bool refused = false;
  try {
    pdem::ParticleState bad = a;
    bad.mass = -1.0;
    system.add_particle(bad);
  } catch (const pdem::Error&) {
    refused = true;
  }
  std::printf("C++: separation speed %.9f m/s, ledger residual %.3g J, Eigen maps agree: %s, bad mass refused: %s\n",
              separation_speed, residual, maps_agree ? "yes" : "no", refused ? "yes" : "no");
  return std::fabs(separation_speed - 1.0) < 1e-6 && residual < 1e-9 && maps_agree && refused ? 0 : 1;
}
