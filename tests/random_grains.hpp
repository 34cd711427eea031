// SPDX-License-Identifier: MIT
#pragma once
// Random, non-overlapping grain configurations for the kernel tests.

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "pdem/system.hpp"

namespace pdem::testing {

// The box of a configuration whose walls are box_wall_list(box).
inline BoxGeometry box_of(const SystemConfig& c) {
  return {c.walls[1].point.x, c.walls[3].point.y, c.walls[5].point.z};
}

// Grains of radius up to r (mass m at radius r, same density for smaller
// ones; radii uniform in [(1 - radius_spread) r, r]) on a jittered cubic
// lattice of spacing `spacing` * 2r filling the box from the floor up, with
// random velocities of rms `speed` per component and random spins of rms
// `spin` (rad/s) per component.
inline void add_random_grains(System& system, int count, double radius, double mass, double spacing, double speed,
                              double spin, unsigned seed, double floor = 0.0, double radius_spread = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const BoxGeometry box = box_of(system.config());
  const double pitch = spacing * 2.0 * radius;
  // One grain per lattice cell of edge `pitch`, kept inside its cell: no overlaps.
  const int nx = static_cast<int>(box.length_x / pitch);
  const int ny = static_cast<int>(box.length_y / pitch);
  const double free_play = 0.5 * (pitch - 2.0 * radius) * 0.99;
  for (int k = 0; k < count; ++k) {
    const int ix = k % nx, iy = (k / nx) % ny, iz = k / (nx * ny);
    ParticleState p;
    const double scale = 1.0 - radius_spread * 0.5 * (1.0 + jitter(rng));
    p.radius = radius * scale;
    p.mass = mass * scale * scale * scale;
    p.position = {ix * pitch + radius + free_play * (1.0 + jitter(rng)),
                  iy * pitch + radius + free_play * (1.0 + jitter(rng)),
                  floor + iz * pitch + radius + free_play * (1.0 + jitter(rng))};
    p.velocity = {speed * gauss(rng), speed * gauss(rng), speed * gauss(rng)};
    p.angular_velocity = {spin * gauss(rng), spin * gauss(rng), spin * gauss(rng)};
    system.add_particle(p);
  }
}

// Every grain's state, by id.
inline std::vector<ParticleState> grain_states(const System& system) {
  std::vector<ParticleState> states;
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system.size()); ++id) states.push_back(system.particle(id));
  return states;
}

// Steps the system with its floor shaken as z_f = A (cos(2 pi f t) - 1).
inline void shake(System& system, int steps, double dt, double amplitude, double frequency) {
  const double omega = 2.0 * std::numbers::pi * frequency;
  for (int k = 1; k <= steps; ++k) {
    const double t = system.time() + dt;
    system.step(dt, amplitude * (std::cos(omega * t) - 1.0), -amplitude * omega * std::sin(omega * t));
  }
}

}  // namespace pdem::testing
