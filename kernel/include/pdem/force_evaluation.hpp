#pragma once
// What one evaluation of all contact forces yields besides the forces and
// torques themselves: the contact energy and wall forces the ledger needs, the
// wall loads, and the deepest overlap for the stability guard.

#include <cstdint>

#include "pdem/box.hpp"

namespace pdem {

struct ForceEvaluation {
  double contact_energy = 0.0;  // sum (2/5) k_n a^{5/2}, J
  // z components of the wall contact forces on the grains, summed (the walls
  // move along z only): total, and its collisional and frictional parts.
  double wall_force_z = 0.0;
  double wall_collision_force_z = 0.0;
  double wall_friction_force_z = 0.0;
  WallLoads wall_loads{};
  // Deepest overlap as a fraction of the smaller radius, and the slot of a
  // grain in it (its partner is looked up only when the guard reports it).
  double deepest_overlap_fraction = 0.0;
  std::int32_t deepest_slot = -1;
};

}  // namespace pdem
