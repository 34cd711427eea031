// SPDX-License-Identifier: MIT
#pragma once
// What bounds the grains: walls, each a plane with its own velocity, and
// periodic boundaries along any of x, y, z (docs/physics.md, The device; the
// damper's box is six walls, box_walls()).
//
// The walls ride on a frame whose translation the caller prescribes step by
// step (System::set_wall_frame, System::step): at time t wall k is the plane
// through point_k + velocity_k t + D(t) with inward normal n_k, and its
// surface moves at velocity_k + D'(t). The damper's base motion is the
// frame's; a wall's own velocity is what it does in the frame (a plate
// sliding along its plane, or a piston moving along its normal).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pdem/vec3.hpp"

namespace pdem {

struct WallPlane {
  Vec3<double> normal{0.0, 0.0, 1.0};    // towards the grains; normalised by the System
  Vec3<double> point{0.0, 0.0, 0.0};     // a point of the plane at time 0, in the frame, m
  Vec3<double> velocity{0.0, 0.0, 0.0};  // the wall's own velocity in the frame, m/s
  std::string name;                      // for messages; may be empty
};

// The most walls a System takes: the vector pass keeps each wall's sums, per
// lane, in fixed-size arrays, and a longer list is a mesh, which this kernel
// does not do.
inline constexpr int max_walls = 16;

// Periodic along an axis: the grains' images repeat every `length` metres,
// and positions are wrapped into [low, low + length) at each neighbour-list
// build. length = 0: not periodic.
struct PeriodicAxis {
  double low = 0.0;     // m
  double length = 0.0;  // m
  bool periodic() const { return length > 0.0; }
};
using Periodicity = std::array<PeriodicAxis, 3>;  // x, y, z

// The damper's enclosure: side walls at x = 0, x = length_x, y = 0,
// y = length_y; the floor at z = 0 and the ceiling at z = height in the frame,
// whose z translation is the floor's height (System::set_floor).
struct BoxGeometry {
  double length_x = 0.03675;  // m
  double length_y = 0.03675;  // m
  double height = 0.12255;    // m, inner height L_z
};

// The box's walls in box_walls() order.
enum class BoxWall : int { x_low = 0, x_high, y_low, y_high, floor, ceiling };
inline constexpr int box_wall_count = 6;

inline std::array<WallPlane, box_wall_count> box_walls(const BoxGeometry& box) {
  return {{{{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {}, "x_low"},
           {{-1.0, 0.0, 0.0}, {box.length_x, 0.0, 0.0}, {}, "x_high"},
           {{0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}, {}, "y_low"},
           {{0.0, -1.0, 0.0}, {0.0, box.length_y, 0.0}, {}, "y_high"},
           {{0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, {}, "floor"},
           {{0.0, 0.0, -1.0}, {0.0, 0.0, box.height}, {}, "ceiling"}}};
}

inline std::vector<WallPlane> box_wall_list(const BoxGeometry& box) {
  const auto walls = box_walls(box);
  return {walls.begin(), walls.end()};
}

// The frame's translation D and its velocity D' (above).
struct WallFrame {
  Vec3<double> displacement{0.0, 0.0, 0.0};  // m
  Vec3<double> velocity{0.0, 0.0, 0.0};      // m/s
};

// What the grains do to one wall, at the latest force evaluation.
struct WallLoad {
  Vec3<double> force{0.0, 0.0, 0.0};  // total force the grains exert on the wall, N
  double power = 0.0;                 // force . wall velocity, W (work the grains do on the wall per second)
  // After a step: the impulse the grains' contacts that began within the
  // last steps gave the wall beyond the trapezoid of `force` (contact_law.hpp,
  // onset_impulse), N s. A host that integrates the wall's motion adds it to
  // the wall's momentum with the step's closing half-kick; zero after an
  // evaluation without a step.
  Vec3<double> onset_impulse{0.0, 0.0, 0.0};
};

}  // namespace pdem
