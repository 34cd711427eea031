#pragma once
// Cell list feeding a Verlet neighbour list with a skin (DESIGN.md, Kernel).
// Positions are taken in the box frame (z measured from the floor), where the
// walls are fixed, so one displacement criterion serves pairs and walls.
//
// The list is full: each pair is stored for both grains, so a force loop over
// grain i writes grain i only (no write conflicts in SIMD or threaded loops).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdem/aligned_array.hpp"
#include "pdem/box.hpp"
#include "pdem/particles.hpp"

namespace pdem {

class NeighborList {
 public:
  // Bins the grains into cells (counting sort), reorders `particles` by cell,
  // and lists every pair closer than R_i + R_j + skin and every grain closer
  // than R + skin/2 to each wall. Valid while no grain moves more than skin/2
  // (box frame) from where it was at the build.
  void build(ParticleArrays& particles, const BoxGeometry& box, double floor_z, double skin);

  // True when some grain has moved more than skin/2 since the last build.
  bool needs_rebuild(const ParticleArrays& particles, double floor_z) const;

  std::size_t pair_count() const { return offsets_.empty() ? 0 : offsets_.back(); }  // entries (twice the pairs)
  const std::int32_t* offsets() const { return offsets_.data(); }
  const std::int32_t* neighbors() const { return neighbors_.data(); }
  const std::vector<std::int32_t>& wall_candidates(Wall w) const { return wall_candidates_[static_cast<int>(w)]; }
  double skin() const { return skin_; }
  // Box-frame positions at the last build, by slot.
  const double* reference_x() const { return reference_x_.data(); }
  const double* reference_y() const { return reference_y_.data(); }
  const double* reference_z() const { return reference_z_.data(); }
  std::size_t builds() const { return builds_; }
  std::size_t memory_bytes() const;

 private:
  std::vector<std::int32_t> offsets_;
  std::vector<std::int32_t> neighbors_;
  std::array<std::vector<std::int32_t>, wall_count> wall_candidates_;
  AlignedArray<double> reference_x_, reference_y_, reference_z_;  // box-frame positions at the build
  // Binning scratch, kept to avoid allocation at each build.
  std::vector<std::int32_t> cell_of_, cell_start_, cell_fill_, order_;
  double skin_ = 0.0;
  std::size_t builds_ = 0;
};

}  // namespace pdem
