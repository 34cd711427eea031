// SPDX-License-Identifier: MIT
#pragma once
// The dense bed of the benchmarks: N grains of 6 mm on a simple cubic
// lattice at `spacing` (0.999 of the diameter: each touches its six lattice
// neighbours, overlap 0.1 % of the diameter), with small random
// displacements and velocities, in a box just around them.

#include <cmath>
#include <cstdint>
#include <random>

#include "pdem/boundaries.hpp"
#include "pdem/vec3.hpp"

namespace pdem::bench {

inline constexpr double diameter = 0.006, pitch = 0.999 * diameter;

inline std::int64_t lattice_side(std::int64_t count) {
  return static_cast<std::int64_t>(std::ceil(std::cbrt(static_cast<double>(count))));
}

// Site k of a simple cubic lattice of `side` sites a side and the given
// spacing, displaced by up to `jitter` along each axis.
inline Vec3<double> lattice_site(std::int64_t k, std::int64_t side, double spacing, double jitter,
                                 std::mt19937_64& rng) {
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  return {(static_cast<double>(k % side) + 0.5) * spacing + offset(rng),
          (static_cast<double>((k / side) % side) + 0.5) * spacing + offset(rng),
          (static_cast<double>(k / (side * side)) + 0.5) * spacing + offset(rng)};
}

inline BoxGeometry lattice_box(std::int64_t side, double spacing) {
  const double length = static_cast<double>(side) * spacing + 0.001 * diameter;
  return {length, length, length};
}

}  // namespace pdem::bench
