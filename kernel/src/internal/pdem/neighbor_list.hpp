// SPDX-License-Identifier: MIT
#pragma once
// Cell list feeding a Verlet neighbour list with a skin (DESIGN.md, Kernel).
// The cells span the grains (or, along a periodic axis, the period); the list
// holds grain pairs only (the walls are tested for every grain).
//
// The list is full (each pair is stored for both grains, so a force loop over
// grain i writes grain i only: no write conflicts in SIMD or threaded loops)
// and neighbour-slot-major: the grains are taken in groups of group_width
// consecutive slots, and a group stores the s-th neighbour of each of its
// grains side by side. A vector loop over the grains of a group then loads
// one register of indices per slot s and keeps each grain in its own lane,
// with no sums across lanes (perf/results/list-layouts-*.md compares this
// with a list per grain).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pdem/aligned_array.hpp"
#include "pdem/boundaries.hpp"
#include "pdem/particles.hpp"

namespace pdem {

class NeighborList {
 public:
  static constexpr int group_width = static_cast<int>(simd_block);

  // Wraps the grains into the periods, bins them into cells (counting sort),
  // reorders `particles` by cell, and lists every pair closer than
  // R_i + R_j + skin (at the minimum image across a period). Valid while no
  // grain moves more than skin/2 from where it was at the build, after
  // subtracting any translation common to all grains.
  // Throws Error (invalid_argument) where a cell holds more grains than fit
  // without overlapping deeper than max_overlap_fraction of the smallest
  // radius (grains placed into each other, or at one point), before their
  // pairs are listed.
  void build(ParticleArrays& particles, const Periodicity& periods, double skin, double max_overlap_fraction = 1.0);

  // Neighbours of the grain in slot i: neighbor(i, s) for s < neighbor_count(i).
  std::int32_t neighbor_count(std::size_t i) const { return counts_[i]; }
  std::int32_t neighbor(std::size_t i, std::int32_t s) const {
    return entries_[group_offsets_[i / group_width] + s * group_width + i % group_width];
  }

  // The layout itself, for the vector loops. Group g holds the slots
  // [g w, g w + w), w = group_width; its s-th row of neighbours is
  // entries()[group_offsets()[g] + s w + lane] for s < group_rows()[g]. A
  // lane past its grain's neighbour_count (or past the last grain) holds its
  // own slot: a valid index, to be masked off.
  std::size_t group_count() const { return group_rows_.size(); }
  const std::int32_t* counts() const { return counts_.data(); }  // padded to group_width with zeros
  const std::int32_t* group_offsets() const { return group_offsets_.data(); }
  const std::int32_t* group_rows() const { return group_rows_.data(); }
  const std::int32_t* entries() const { return entries_.data(); }

  // The most groups by which a group's neighbours lie ahead of it: a pass
  // that has moved the grains of groups up to g + lookahead_groups() can
  // evaluate group g's forces. The pairs are listed both ways, so no group's
  // neighbours lie farther behind it either.
  std::int64_t lookahead_groups() const { return lookahead_groups_; }

  std::size_t pair_count() const { return pair_count_; }          // entries (twice the pairs)
  std::size_t stored_entries() const { return entries_.size(); }  // with the padding of each group's rows
  double skin() const { return skin_; }
  // Positions at the last build, by slot.
  const double* reference_x() const { return reference_x_.data(); }
  const double* reference_y() const { return reference_y_.data(); }
  const double* reference_z() const { return reference_z_.data(); }
  std::size_t builds() const { return builds_; }
  std::size_t memory_bytes() const;

 private:
  AlignedArray<std::int32_t> counts_;
  std::vector<std::int32_t> group_offsets_, group_rows_, entries_;
  AlignedArray<double> reference_x_, reference_y_, reference_z_;  // positions at the build
  // Build scratch, kept to avoid allocation at each build: the binning, and
  // the list per grain (CSR) that the groups are transposed from.
  std::vector<std::int32_t> cell_of_, cell_start_, cell_fill_, order_, found_offsets_, found_;
  std::size_t pair_count_ = 0;
  std::int64_t lookahead_groups_ = 0;
  double skin_ = 0.0;
  std::size_t builds_ = 0;
};

}  // namespace pdem
