#pragma once
// The enclosure as the kernel sees it: six axis-aligned walls. Side walls at
// x = 0, x = length_x, y = 0, y = length_y; the floor at a height the caller
// sets every step, the ceiling at floor + height. All six move together in z
// with the floor's velocity (PHYSICS.md section 3).

#include <array>

#include "pdem/vec3.hpp"

namespace pdem {

struct BoxGeometry {
  double length_x = 0.03675;  // m
  double length_y = 0.03675;  // m
  double height = 0.12255;    // m, inner height L_z
};

enum class Wall : int { x_low = 0, x_high, y_low, y_high, floor, ceiling };
inline constexpr int wall_count = 6;

inline const char* wall_name(Wall w) {
  constexpr const char* names[wall_count] = {"x_low", "x_high", "y_low", "y_high", "floor", "ceiling"};
  return names[static_cast<int>(w)];
}

// Distance of a point (z measured from the floor) to each wall plane, inward positive.
inline std::array<double, wall_count> wall_distances(const BoxGeometry& box, double x, double y, double z_above_floor) {
  return {x, box.length_x - x, y, box.length_y - y, z_above_floor, box.height - z_above_floor};
}

// What the grains do to one wall, at the latest force evaluation.
struct WallLoad {
  Vec3<double> force{0.0, 0.0, 0.0};  // total force the grains exert on the wall, N
  double power = 0.0;                 // force . wall velocity, W (work the grains do on the wall per second)
};

using WallLoads = std::array<WallLoad, wall_count>;

}  // namespace pdem
