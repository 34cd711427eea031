// SPDX-License-Identifier: MIT
#pragma once
// What a System holds of the kernel's internal types: the grains'
// structure-of-arrays, the neighbour list, and the walls and periods as the
// passes see them. Out of the installed header (system.hpp), so that a host
// compiles against the API alone and the layout can change under it.

#include <array>
#include <vector>

#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"
#include "pdem/system.hpp"
#include "pdem/walls_now.hpp"

namespace pdem {

struct System::Storage {
  ParticleArrays particles;
  NeighborList neighbors;
  std::array<WallNow, max_walls> walls_now{};  // place_walls()
  PeriodsNow periods{};
  std::vector<double> scratch;  // per-grain room for the setters' checks, kept between calls
};

}  // namespace pdem
