// SPDX-License-Identifier: MIT
#pragma once
// What one evaluation of all contact forces yields besides the forces and
// torques themselves: the contact energy, the wall loads and what the ledger
// needs of the walls, and the overlap guard's finding.

#include <array>
#include <cstdint>

#include "pdem/boundaries.hpp"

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
  int wall_count = 0;           // the entries of the arrays below that hold walls
  std::array<WallLoad, max_walls> wall_loads{};
  // What the ledger needs of each wall's contacts, summed over its grains:
  // the collisional part of the normal force on the grains (along the wall's
  // normal), and the frictional force on them; and of the impulse of the
  // contacts that began within the last steps (WallLoad::onset_impulse),
  // the collisional part along the normal and the frictional part, N s.
  std::array<double, max_walls> wall_collision_normal{};
  std::array<Vec3<double>, max_walls> wall_friction{};
  std::array<double, max_walls> wall_onset_collision{};
  std::array<Vec3<double>, max_walls> wall_onset_friction{};
  // The slot of the grain whose overlap exceeds max_overlap_fraction of the
  // smaller radius by most (a - limit min(R_i, R_j), the first slot on ties),
  // or -1 when none does. The guard looks up the overlap itself only then.
  std::int32_t overlap_limit_slot = -1;
  ContactLawCounts law;

  // Empty, for an evaluation with `walls` walls (zeroing the wall arrays'
  // first entries only: every step starts one).
  void reset(int walls) {
    contact_energy = 0.0;
    wall_count = walls;
    for (int w = 0; w < walls; ++w) {
      wall_loads[w] = WallLoad{}, wall_collision_normal[w] = 0.0, wall_friction[w] = {0.0, 0.0, 0.0};
      wall_onset_collision[w] = 0.0, wall_onset_friction[w] = {0.0, 0.0, 0.0};
    }
    overlap_limit_slot = -1;
    law = ContactLawCounts{};
  }
};

}  // namespace pdem
