// SPDX-License-Identifier: MIT
#pragma once
// The walls and periodic boundaries as the kernel's passes see them: each
// wall's plane and surface velocity at the pass's instant (boundaries.hpp
// gives them in the frame), and each axis's period. Plain numbers, for the
// scalar and the vector passes alike (the vector code sees no pdem type with
// member functions). Internal to the kernel (not installed).

namespace pdem {

struct WallNow {
  double normal[3];    // unit, towards the grains
  double offset;       // the plane: normal . r = offset
  double velocity[3];  // of the wall's surface, m/s
  // k where the normal is +e_k or -e_k (a box's walls), else -1: the
  // vector passes then take the distance from one coordinate (the same
  // number, since the other components are zero).
  int axis;
};

struct PeriodsNow {
  double length[3];          // per axis; 0 where not periodic
  double inverse_length[3];  // 0 where not periodic
  bool any;
};

// The minimum image of one component of a separation: d - L nearbyint(d / L),
// d itself where L = 0. The vector passes spell out the same expression.
inline double minimum_image(double d, double length, double inverse_length) {
  return d - length * __builtin_nearbyint(d * inverse_length);
}

}  // namespace pdem
