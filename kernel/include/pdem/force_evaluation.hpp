#pragma once
// What one evaluation of all contact forces yields besides the forces and
// torques themselves: the contact energy and wall forces the ledger needs, the
// wall loads, and the overlap guard's finding.

#include <cstdint>

#include "pdem/box.hpp"

namespace pdem {

// How often the contact law ran, and for how many contacts: grain-grain ones
// (each pair from both sides) and grain-wall ones. The vector kernels run it
// once for a register of lanes, so contacts / (evaluations x the instruction
// set's lanes) is the share of the law's lanes that held a contact.
struct ContactLawCounts {
  std::int64_t evaluations = 0;
  std::int64_t contacts = 0;
};

struct ForceEvaluation {
  double contact_energy = 0.0;  // sum (2/5) k_n a^{5/2}, J
  // z components of the wall contact forces on the grains, summed (the walls
  // move along z only): total, and its collisional and frictional parts.
  double wall_force_z = 0.0;
  double wall_collision_force_z = 0.0;
  double wall_friction_force_z = 0.0;
  WallLoads wall_loads{};
  // The slot of the grain whose overlap exceeds max_overlap_fraction of the
  // smaller radius by most (a - limit min(R_i, R_j), the first slot on ties),
  // or -1 when none does. The guard looks up the overlap itself only then.
  std::int32_t overlap_limit_slot = -1;
  ContactLawCounts law;
};

}  // namespace pdem
