// SPDX-License-Identifier: MIT
#pragma once
// The grains' state as a file that visualisers and other codes read:
// extended XYZ (OVITO, ASE, ParaView through ASE), one line per grain with
// its position, velocity, spin, radius and mass, in SI units (docs/output.md).
// pdem writes it with --write-state and starts from it with --state.

#include <limits>
#include <string>
#include <vector>

#include "pdem/system.hpp"

namespace pdem::damper {

struct GrainsState {
  std::vector<ParticleState> grains;  // in id order; positions in the world frame, m
  double floor = 0.0;                 // the floor's height when the state was taken, m
  double floor_velocity = 0.0;        // the floor's velocity then, m/s
  double time = 0.0;                  // s since the drive started (0 for a settled bed)
  Vec3<double> box{0.0, 0.0, 0.0};    // the enclosure's inner size, m
  // The drive then, where the state was taken while driven (pdem run --continue
  // goes on from it): its frequency (NaN for a settled bed, never driven) and
  // its phase w t + phi, rad (the base at A cos of it, or the enclosure in
  // prescribed mode), at a whole number of its cycles.
  double frequency = std::numeric_limits<double>::quiet_NaN();
  double drive_phase = 0.0;
  std::string source;  // the file it was read from, for messages (empty: made in memory)
};

// The extended XYZ text of one frame, in the conventions OVITO documents and
// ASE reads: the grain count; a comment line with
// Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Origin="0 0 0" Properties=... Time=...
// pdem_floor=... pdem_floor_velocity=... (and pdem_frequency=...
// pdem_drive_phase=... for a driven state); then one line per grain,
// "X x y z vx vy vz px py pz wx wy wz radius mass" (X: ASE's symbol for a
// particle that is no chemical element; p = m v, ASE's momenta), each number
// with 17 significant digits (read back exactly; a height, written above the
// floor and read back onto it, to a rounding of that sum). Positions are in the
// enclosure's frame, from its floor's corner (x, y, z - floor), so that they
// lie in the cell every reader draws; pdem_floor gives the floor's height.
std::string extended_xyz(const GrainsState& state);

// Reads what extended_xyz writes (the Properties it names, in that order),
// or the world-frame files of pdem before it (Properties
// ...:velo:R:3:omega:R:3:radius:R:1:mass:R:1, positions in the world frame);
// throws SceneError naming the file, the line and the problem.
GrainsState read_extended_xyz(const std::string& path);

}  // namespace pdem::damper
