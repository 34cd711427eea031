// SPDX-License-Identifier: MIT
#pragma once
// The grains' state as a file that visualisers and other codes read:
// extended XYZ (OVITO, ASE, ParaView through ASE), one line per grain with
// its position, velocity, spin, radius and mass, in SI units (docs/output.md).
// pdem writes it with --write-state and starts from it with --state.

#include <string>
#include <vector>

#include "pdem/system.hpp"

namespace pdem::damper {

struct GrainsState {
  std::vector<ParticleState> grains;  // in id order; positions in the world frame, m
  double floor = 0.0;                 // the floor's height when the state was taken, m
  double time = 0.0;                  // s since the drive started (0 for a settled bed)
  Vec3<double> box{0.0, 0.0, 0.0};    // the enclosure's inner size, m
};

// The extended XYZ text: the grain count, a comment line with
// Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Origin="0 0 floor" Properties=... Time=...
// pdem_floor=..., and one line "X x y z vx vy vz wx wy wz radius mass" per
// grain (X: ASE's symbol for a particle that is no chemical element), each number with 17 significant digits (read back exactly).
std::string extended_xyz(const GrainsState& state);

// Reads what extended_xyz writes (the Properties it names, in that order);
// throws SceneError naming the file, the line and the problem.
GrainsState read_extended_xyz(const std::string& path);

}  // namespace pdem::damper
