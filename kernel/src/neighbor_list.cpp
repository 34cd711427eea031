#include "pdem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdem {
namespace {

struct CellGrid {
  int nx, ny, nz;
  double inv_x, inv_y, inv_z;  // cells per metre

  // Cells of at least min_edge (so that a grain's neighbours lie in its own
  // and the 26 adjacent cells) and at most max_cells of them: in a box large
  // against its grains the cells grow, so that the cell array stays of the
  // order of the grain count, not of the box volume.
  CellGrid(const BoxGeometry& box, double min_edge, std::size_t max_cells) {
    // No grains (or only points) give no edge: one cell then, or as many as fit.
    double edge = min_edge > 0.0 && std::isfinite(min_edge) ? min_edge : std::max({box.length_x, box.length_y, box.height});
    auto cells_along = [&](double length) { return std::max(1.0, std::floor(length / edge)); };
    for (;;) {
      const double count = cells_along(box.length_x) * cells_along(box.length_y) * cells_along(box.height);
      if (count <= static_cast<double>(max_cells)) break;
      edge *= std::max(1.01, std::cbrt(count / static_cast<double>(max_cells)));
    }
    nx = static_cast<int>(cells_along(box.length_x));
    ny = static_cast<int>(cells_along(box.length_y));
    nz = static_cast<int>(cells_along(box.height));
    inv_x = nx / box.length_x;
    inv_y = ny / box.length_y;
    inv_z = nz / box.height;
  }
  int count() const { return nx * ny * nz; }  // at most max_cells, so no overflow
  // Clamped in floating point, before the conversion: a coordinate far
  // outside the box (or NaN, which lands in cell 0) has no int to convert to.
  static int clamp_index(double coordinate, double inv, int n) {
    const double c = coordinate * inv;
    return c >= static_cast<double>(n - 1) ? n - 1 : c > 0.0 ? static_cast<int>(c) : 0;
  }
  int cx(double x) const { return clamp_index(x, inv_x, nx); }
  int cy(double y) const { return clamp_index(y, inv_y, ny); }
  int cz(double z) const { return clamp_index(z, inv_z, nz); }
  int index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
};

}  // namespace

void NeighborList::build(ParticleArrays& p, const BoxGeometry& box, double floor_z, double skin) {
  skin_ = skin;
  ++builds_;
  const std::size_t n = p.size();
  double max_radius = 0.0;
  for (std::size_t i = 0; i < n; ++i) max_radius = std::max(max_radius, p.radius[i]);
  // Up to 8 cells a grain (and 4096 for few grains): the cells of a dense
  // bed, whose cell holds about one grain, are never coarsened.
  const CellGrid grid(box, 2.0 * max_radius + skin,
                      std::min<std::size_t>(std::max<std::size_t>(4096, 8 * n), std::numeric_limits<int>::max()));

  // Counting sort by cell; the particle arrays are then reordered so that each
  // cell's grains are contiguous (memory locality for the force loop).
  cell_of_.resize(n);
  cell_start_.assign(grid.count() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = grid.index(grid.cx(p.x[i]), grid.cy(p.y[i]), grid.cz(p.z[i] - floor_z));
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (int c = 0; c < grid.count(); ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[cell_fill_[cell_of_[i]]++] = static_cast<std::int32_t>(i);
  p.permute(order_);

  // Each grain's neighbours, found cell by cell (CSR).
  found_offsets_.assign(n + 1, 0);
  found_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double zi = p.z[i] - floor_z;
    const int ix = grid.cx(p.x[i]), iy = grid.cy(p.y[i]), iz = grid.cz(zi);
    for (int jz = std::max(0, iz - 1); jz <= std::min(grid.nz - 1, iz + 1); ++jz) {
      for (int jy = std::max(0, iy - 1); jy <= std::min(grid.ny - 1, iy + 1); ++jy) {
        for (int jx = std::max(0, ix - 1); jx <= std::min(grid.nx - 1, ix + 1); ++jx) {
          const int c = grid.index(jx, jy, jz);
          for (std::int32_t j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
            if (static_cast<std::size_t>(j) == i) continue;
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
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
