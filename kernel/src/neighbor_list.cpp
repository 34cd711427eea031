// SPDX-License-Identifier: MIT
#include "pdem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "pdem/error.hpp"
#include "pdem/walls_now.hpp"

namespace pdem {
namespace {

// Along each axis: the period, or the span of the grains at the build.
struct CellGrid {
  int n[3];
  double low[3], inv[3];  // the grid's origin; cells per metre
  bool periodic[3];

  // Cells of at least min_edge (so that a grain's neighbours lie in its own
  // and the 26 adjacent cells) and at most max_cells of them: where the
  // grains spread far apart the cells grow, so that the cell array stays of
  // the order of the grain count, not of the volume. A period holds at least
  // three cells (System checks), so that the adjacent cells across it are distinct.
  CellGrid(const double (&span_low)[3], const double (&span_high)[3], const Periodicity& periods, double min_edge,
           std::size_t max_cells) {
    double length[3];
    for (int k = 0; k < 3; ++k) {
      periodic[k] = periods[k].periodic();
      low[k] = periodic[k] ? periods[k].low : span_low[k];
      length[k] = periodic[k] ? periods[k].length : std::max(span_high[k] - span_low[k], 0.0);
    }
    // No grains (or only points) give no edge: one cell then, or as many as fit.
    double edge = min_edge > 0.0 && std::isfinite(min_edge) ? min_edge : std::max({length[0], length[1], length[2]});
    auto cells_along = [&](int k) {
      const double cells = edge > 0.0 ? std::floor(length[k] / edge) : 1.0;
      return periodic[k] ? std::max(3.0, cells) : std::max(1.0, cells);
    };
    for (;;) {
      const double count = cells_along(0) * cells_along(1) * cells_along(2);
      if (count <= static_cast<double>(max_cells)) break;
      edge *= std::max(1.01, std::cbrt(count / static_cast<double>(max_cells)));
    }
    for (int k = 0; k < 3; ++k) {
      n[k] = static_cast<int>(cells_along(k));
      inv[k] = length[k] > 0.0 ? n[k] / length[k] : 0.0;
    }
  }
  int count() const { return n[0] * n[1] * n[2]; }  // at most max_cells, so no overflow
  // Clamped in floating point, before the conversion: a coordinate far
  // outside the grid (or NaN, which lands in cell 0) has no int to convert to.
  int cell(int k, double coordinate) const {
    const double c = (coordinate - low[k]) * inv[k];
    return c >= static_cast<double>(n[k] - 1) ? n[k] - 1 : c > 0.0 ? static_cast<int>(c) : 0;
  }
  // The cell `offset` cells along from `c`, across the period; -1 past a non-periodic end.
  int neighbour(int k, int c, int offset) const {
    const int m = c + offset;
    if (m >= 0 && m < n[k]) return m;
    return periodic[k] ? (m + n[k]) % n[k] : -1;
  }
  int index(int ix, int iy, int iz) const { return (iz * n[1] + iy) * n[0] + ix; }
};

}  // namespace

void NeighborList::build(ParticleArrays& p, const Periodicity& periods, double skin, double max_overlap_fraction) {
  skin_ = skin;
  ++builds_;
  const std::size_t n = p.size();
  double max_radius = 0.0, min_radius = HUGE_VAL;
  for (std::size_t i = 0; i < n; ++i)
    max_radius = std::max(max_radius, p.radius[i]), min_radius = std::min(min_radius, p.radius[i]);
  // Along a periodic axis, every grain into its period first: the cells and
  // the reference positions are then those of the wrapped grains.
  double* coordinates[3] = {p.x.data(), p.y.data(), p.z.data()};
  double span_low[3] = {0.0, 0.0, 0.0}, span_high[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    double* c = coordinates[k];
    if (periods[k].periodic()) {
      const double low = periods[k].low, length = periods[k].length;
      for (std::size_t i = 0; i < n; ++i) {
        c[i] -= length * std::floor((c[i] - low) / length);
        if (c[i] >= low + length) c[i] = low;  // floor's rounding can leave low + length itself (a NaN stays)
      }
    }
    // fmin and fmax pass over a NaN coordinate, which the System reports as outside.
    span_low[k] = n > 0 ? HUGE_VAL : 0.0, span_high[k] = n > 0 ? -HUGE_VAL : 0.0;
    for (std::size_t i = 0; i < n; ++i)
      span_low[k] = std::fmin(span_low[k], c[i]), span_high[k] = std::fmax(span_high[k], c[i]);
    if (!(span_low[k] <= span_high[k])) span_low[k] = span_high[k] = 0.0;
  }
  // Up to 8 cells a grain (and 4096 for few grains): the cells of a dense
  // bed, whose cell holds about one grain, are never coarsened.
  const CellGrid grid(span_low, span_high, periods, 2.0 * max_radius + skin,
                      std::min<std::size_t>(std::max<std::size_t>(4096, 8 * n), std::numeric_limits<int>::max()));
  double period_length[3], inverse_period[3];
  for (int k = 0; k < 3; ++k) {
    period_length[k] = periods[k].periodic() ? periods[k].length : 0.0;
    inverse_period[k] = periods[k].periodic() ? 1.0 / periods[k].length : 0.0;
  }
  // Without periods the minimum image is skipped: its rounding is a call
  // into libm on a baseline x86-64 build (the damper's builds cost 1.7x).
  const bool periodic = periods[0].periodic() || periods[1].periodic() || periods[2].periodic();

  // Counting sort by cell; the particle arrays are then reordered so that each
  // cell's grains are contiguous (memory locality for the force loop).
  cell_of_.resize(n);
  cell_start_.assign(grid.count() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = grid.index(grid.cell(0, p.x[i]), grid.cell(1, p.y[i]), grid.cell(2, p.z[i]));
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  // Grains that overlap no deeper than max_overlap_fraction of the smaller
  // radius have centres at least (2 - f) R_min apart, so balls of radius
  // (1 - f/2) R_min about them are disjoint, and a cell (edges e_k) holds at
  // most prod(e_k + 2 r) / (4/3 pi r^3) of them. More is grains placed into
  // each other (or at one point), whose pairs would fill the memory before
  // the overlap guard could name them: refused here, before the pairs.
  if (n > 0) {
    const double r = (1.0 - 0.5 * max_overlap_fraction) * min_radius;
    double room = 1.0;
    for (int k = 0; k < 3; ++k) room *= (grid.inv[k] > 0.0 ? 1.0 / grid.inv[k] : 0.0) + 2.0 * r;  // 0: one coordinate
    const double fit = room / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    std::int32_t fullest = 0;
    for (int c = 0; c < grid.count(); ++c) fullest = std::max(fullest, cell_start_[c + 1]);
    if (static_cast<double>(fullest) > fit + 1.0) {
      std::ostringstream text;
      text << fullest << " grains in one cell of the neighbour list, where at most " << std::floor(fit + 1.0)
           << " fit without overlapping deeper than max_overlap_fraction = " << max_overlap_fraction
           << " of the smallest radius (" << min_radius << " m)";
      throw Error(ErrorKind::invalid_argument, text.str());
    }
  }
  for (int c = 0; c < grid.count(); ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[cell_fill_[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  p.permute(order_);

  // Each grain's neighbours, found cell by cell (CSR), at their minimum image
  // across a period.
  found_offsets_.assign(n + 1, 0);
  found_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const int home[3] = {grid.cell(0, p.x[i]), grid.cell(1, p.y[i]), grid.cell(2, p.z[i])};
    for (int oz = -1; oz <= 1; ++oz) {
      const int jz = grid.neighbour(2, home[2], oz);
      if (jz < 0) continue;
      for (int oy = -1; oy <= 1; ++oy) {
        const int jy = grid.neighbour(1, home[1], oy);
        if (jy < 0) continue;
        for (int ox = -1; ox <= 1; ++ox) {
          const int jx = grid.neighbour(0, home[0], ox);
          if (jx < 0) continue;
          const int c = grid.index(jx, jy, jz);
          for (std::int32_t j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
            if (static_cast<std::size_t>(j) == i) continue;
            double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
            if (periodic) {
              dx = minimum_image(dx, period_length[0], inverse_period[0]);
              dy = minimum_image(dy, period_length[1], inverse_period[1]);
              dz = minimum_image(dz, period_length[2], inverse_period[2]);
            }
            const double reach = p.radius[i] + p.radius[j] + skin;
            if (dx * dx + dy * dy + dz * dz < reach * reach) found_.push_back(j);
          }
        }
      }
    }
    found_offsets_[i + 1] = static_cast<std::int32_t>(found_.size());
  }
  pair_count_ = found_.size();

  // Transposed into groups of group_width slots, row s holding each grain's
  // s-th neighbour; a lane with fewer neighbours (or no grain) repeats its own slot.
  const std::size_t groups = (n + group_width - 1) / group_width;
  counts_.resize(n);
  group_offsets_.resize(groups);
  group_rows_.resize(groups);
  entries_.clear();
  lookahead_groups_ = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    std::int32_t rows = 0;
    for (std::size_t i = g * group_width; i < std::min(n, (g + 1) * group_width); ++i) {
      counts_[i] = found_offsets_[i + 1] - found_offsets_[i];
      rows = std::max(rows, counts_[i]);
    }
    group_offsets_[g] = static_cast<std::int32_t>(entries_.size());
    group_rows_[g] = rows;
    for (std::int32_t s = 0; s < rows; ++s) {
      for (std::size_t lane = 0; lane < static_cast<std::size_t>(group_width); ++lane) {
        const std::size_t i = g * group_width + lane;
        const bool listed = i < n && s < counts_[i];
        const std::int32_t j = listed ? found_[found_offsets_[i] + s] : static_cast<std::int32_t>(i);
        entries_.push_back(j);
        lookahead_groups_ = std::max(lookahead_groups_, static_cast<std::int64_t>(j / group_width) -
                                                            static_cast<std::int64_t>(g));
      }
    }
  }

  reference_x_.resize(n), reference_y_.resize(n), reference_z_.resize(n);
  for (std::size_t i = 0; i < n; ++i) reference_x_[i] = p.x[i], reference_y_[i] = p.y[i], reference_z_[i] = p.z[i];
}

std::size_t NeighborList::memory_bytes() const {
  std::size_t bytes = counts_.padded_size() * sizeof(std::int32_t) + 3 * reference_x_.padded_size() * sizeof(double);
  for (const auto* v : {&group_offsets_, &group_rows_, &entries_, &cell_of_, &cell_start_, &cell_fill_, &order_,
                        &found_offsets_, &found_})
    bytes += v->capacity() * sizeof(std::int32_t);
  return bytes;
}

}  // namespace pdem
