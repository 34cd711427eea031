// SPDX-License-Identifier: MIT
// The list-layout study's force loops, compiled for AVX-512 (list_layouts.hpp).
#include <immintrin.h>


#include "list_layouts.hpp"
#include "merged_contact_row.hpp"
#include "simd/avx512.hpp"

namespace pdem::layout_study {
namespace {

using Real = simd_avx512::Real;
using Mask = simd_avx512::Mask;
using Index = simd_avx512::Index;
using V = Vec3<Real>;
constexpr int width = Real::width;

struct Contact {
  V force_on_i, torque_on_i, torque_on_j;
};

// The law for one row (separation r_i - r_j), in the lanes in contact; the
// torque arms are the radii (the paper's law).
inline Contact row_contact(const ContactParameters& law, const V& separation, Real distance_squared, Real radius_i,
                           Real radius_j, const V& vi, const V& vj, const V& wi, const V& wj, Mask touching) {
  const Real zero(0.0), one(1.0);
  const Real inverse_distance = inverse_sqrt(select(touching, distance_squared, one));
  const Real distance = select(touching, distance_squared, one) * inverse_distance;
  const V normal = inverse_distance * separation;
  const Real overlap = select(touching, radius_i + radius_j - distance, zero);
  const V contact_velocity = (vi - vj) - cross(radius_i * wi + radius_j * wj, normal);
  const auto c = contact_response<Real, true, true>(law, overlap, normal, contact_velocity);
  const Real normal_force = select(touching, c.normal_force, zero);
  const V tangential{select(touching, c.tangential_force.x, zero), select(touching, c.tangential_force.y, zero),
                     select(touching, c.tangential_force.z, zero)};
  const V n_cross_t = cross(normal, tangential);
  return {normal_force * normal + tangential, -(radius_i * n_cross_t), -(radius_j * n_cross_t)};
}

struct Grain {
  V r, v, w;
  Real radius;
};

inline Grain load_group(const GrainArrays& a, std::int64_t base) {
  return {V{Real::load(a.x + base), Real::load(a.y + base), Real::load(a.z + base)},
          V{Real::load(a.vx + base), Real::load(a.vy + base), Real::load(a.vz + base)},
          V{Real::load(a.wx + base), Real::load(a.wy + base), Real::load(a.wz + base)}, Real::load(a.radius + base)};
}

inline V gather3(const double* x, const double* y, const double* z, Index index) {
  return {Real::gather(x, index), Real::gather(y, index), Real::gather(z, index)};
}

inline void scatter_add(double* base, Index index, Mask mask, Real add) {
  const Real sum = Real::gather(base, index) + add;
  _mm512_mask_i32scatter_pd(base, mask.bits, index.v, sum.v, 8);
}

}  // namespace

// The loops work on local copies of their inputs, as the kernel does: the
// compiler then knows that the stores leave them alone (the grains' arrays
// hold a double, and so does the law), instead of reloading them after each.
void forces_full_list(const GrainArrays& grains, const FullList& full, const ContactParameters& contact_law,
                      Forces out) {
  const GrainArrays a = grains;
  const FullList list = full;
  const ContactParameters law = contact_law;
  const Real zero(0.0), largest_radius(a.largest_radius);
  for (std::int64_t g = 0; g < a.groups; ++g) {
    const std::int64_t base = g * width;
    const Grain i = load_group(a, base);
    const Real neighbours = Real::load_int32(list.counts + base);
    const Real reach = i.radius + largest_radius, reach_squared = reach * reach;
    V force{zero, zero, zero}, torque{zero, zero, zero};
    // As the kernel does (simd_kernels.hpp): contact rows whose touching lanes
    // are disjoint are merged into one row for the law; the pass past the
    // last row flushes the merged one.
    MergedContactRow<Real> merged;
    const std::int32_t* row = list.entries + list.offsets[g];
    const std::int32_t rows = list.rows[g];
    for (std::int32_t s = 0; s < rows || (s == rows && any(merged.lanes)); ++s, row += width) {
      const bool last = s == rows;
      Mask touching{0};
      V separation{zero, zero, zero};
      Real distance_squared = zero, radius_j = zero;
      if (!last) {
        separation = i.r - gather3(a.x, a.y, a.z, Index::load(row));
        distance_squared = dot(separation, separation);
        const auto near = (Real(static_cast<double>(s)) < neighbours) & (distance_squared < reach_squared);
        if (none(near)) continue;
        radius_j = Real::gather(a.radius, row);
        const Real contact_distance = i.radius + radius_j;
        touching = near & (distance_squared < contact_distance * contact_distance);
        if (none(touching)) continue;
        if (none(merged.lanes & touching)) {
          merged.take(touching, Index::load(row), separation, distance_squared, radius_j);
          continue;
        }
      }
      // The law takes the merged row; this one (if any) starts the next.
      Index index{};
      merged.exchange(touching, index, separation, distance_squared, radius_j, last ? Index{} : Index::load(row));
      const Contact c = row_contact(law, separation, distance_squared, i.radius, radius_j, i.v,
                                    gather3(a.vx, a.vy, a.vz, index), i.w, gather3(a.wx, a.wy, a.wz, index), touching);
      force = force + c.force_on_i, torque = torque + c.torque_on_i;
    }
    force.x.store(out.fx + base), force.y.store(out.fy + base), force.z.store(out.fz + base);
    torque.x.store(out.tx + base), torque.y.store(out.ty + base), torque.z.store(out.tz + base);
  }
}

std::int64_t touching_lanes_full_list(const GrainArrays& grains, const FullList& full) {
  const GrainArrays a = grains;
  const FullList list = full;
  const Real largest_radius(a.largest_radius);
  std::int64_t touching_lanes = 0;
  for (std::int64_t g = 0; g < a.groups; ++g) {
    const std::int64_t base = g * width;
    const V ri{Real::load(a.x + base), Real::load(a.y + base), Real::load(a.z + base)};
    const Real radius_i = Real::load(a.radius + base);
    const Real neighbours = Real::load_int32(list.counts + base);
    const Real reach = radius_i + largest_radius, reach_squared = reach * reach;
    const std::int32_t* row = list.entries + list.offsets[g];
    for (std::int32_t s = 0; s < list.rows[g]; ++s, row += width) {
      const V separation = ri - gather3(a.x, a.y, a.z, Index::load(row));
      const Real distance_squared = dot(separation, separation);
      const auto near = (Real(static_cast<double>(s)) < neighbours) & (distance_squared < reach_squared);
      if (none(near)) continue;
      const Real contact_distance = radius_i + Real::gather(a.radius, row);
      touching_lanes += count(near & (distance_squared < contact_distance * contact_distance));
    }
  }
  return touching_lanes;
}

void forces_half_list(const GrainArrays& grains, const HalfList& half, const ContactParameters& contact_law,
                      Forces out) {
  const GrainArrays a = grains;
  const HalfList list = half;
  const ContactParameters law = contact_law;
  const Real zero(0.0), largest_radius(a.largest_radius);
  for (std::int64_t g = 0; g < a.groups; ++g) {
    const std::int64_t base = g * width;
    const Grain i = load_group(a, base);
    const Real reach = i.radius + largest_radius, reach_squared = reach * reach;
    V force{zero, zero, zero}, torque{zero, zero, zero};
    const std::int32_t first = list.offsets[g];
    for (std::int32_t s = 0; s < list.rows[g]; ++s) {
      const Index index = Index::load(list.entries + first + s * width);
      const V separation = i.r - gather3(a.x, a.y, a.z, index);
      const Real distance_squared = dot(separation, separation);
      // The largest radius rules most rows out before the radii are gathered, as in the full list.
      const auto near = Mask{list.masks[first / width + s]} & (distance_squared < reach_squared);
      if (none(near)) continue;
      const Real radius_j = Real::gather(a.radius, index);
      const Real contact_distance = i.radius + radius_j;
      const auto touching = near & (distance_squared < contact_distance * contact_distance);
      if (none(touching)) continue;
      const Contact c = row_contact(law, separation, distance_squared, i.radius, radius_j, i.v,
                                    gather3(a.vx, a.vy, a.vz, index), i.w, gather3(a.wx, a.wy, a.wz, index), touching);
      force = force + c.force_on_i, torque = torque + c.torque_on_i;
      // The partners, each named once in this row: no two lanes write one slot.
      scatter_add(out.fx, index, touching, -c.force_on_i.x);
      scatter_add(out.fy, index, touching, -c.force_on_i.y);
      scatter_add(out.fz, index, touching, -c.force_on_i.z);
      scatter_add(out.tx, index, touching, c.torque_on_j.x);
      scatter_add(out.ty, index, touching, c.torque_on_j.y);
      scatter_add(out.tz, index, touching, c.torque_on_j.z);
    }
    // After the scatters, which earlier groups and this group's own rows made.
    (Real::load(out.fx + base) + force.x).store(out.fx + base);
    (Real::load(out.fy + base) + force.y).store(out.fy + base);
    (Real::load(out.fz + base) + force.z).store(out.fz + base);
    (Real::load(out.tx + base) + torque.x).store(out.tx + base);
    (Real::load(out.ty + base) + torque.y).store(out.ty + base);
    (Real::load(out.tz + base) + torque.z).store(out.tz + base);
  }
}

double law_on_packed_pairs(const PackedPairs& packed, const ContactParameters& contact_law) {
  const PackedPairs c = packed;
  const ContactParameters law = contact_law;
  const Real zero(0.0);
  V force{zero, zero, zero}, torque_i{zero, zero, zero}, torque_j{zero, zero, zero};
  for (std::int64_t k = 0; k < c.count; k += width) {
    const V separation{Real::load(c.sx + k), Real::load(c.sy + k), Real::load(c.sz + k)};
    const V vi{Real::load(c.vix + k), Real::load(c.viy + k), Real::load(c.viz + k)};
    const V vj{Real::load(c.vjx + k), Real::load(c.vjy + k), Real::load(c.vjz + k)};
    const V wi{Real::load(c.wix + k), Real::load(c.wiy + k), Real::load(c.wiz + k)};
    const V wj{Real::load(c.wjx + k), Real::load(c.wjy + k), Real::load(c.wjz + k)};
    const Contact contact = row_contact(law, separation, dot(separation, separation), Real::load(c.radius_i + k),
                                        Real::load(c.radius_j + k), vi, vj, wi, wj, Real::first(width));
    force = force + contact.force_on_i;
    torque_i = torque_i + contact.torque_on_i, torque_j = torque_j + contact.torque_on_j;
  }
  return sum(force.x + force.y + force.z + torque_i.x + torque_i.y + torque_i.z + torque_j.x + torque_j.y + torque_j.z);
}

double free_flight_floor(const FreeFlightState& state, double step) {
  const FreeFlightState a = state;
  const Real zero(0.0), dt(step), half_dt(0.5 * step), gravity(9.81), box(a.box);
  // As the kernel does, each vector's valid lanes are masked, at run time.
  auto valid_lanes = [&](std::int64_t i) { return Real::first(a.count - i < width ? static_cast<int>(a.count - i) : width); };
  for (std::int64_t i = 0; i < a.count; i += width) {
    const Mask valid = valid_lanes(i);
    const Real inv_mass = Real::load(a.inv_mass + i), inv_inertia = Real::load(a.inv_inertia + i);
    const V f{Real::load(a.fx + i) * inv_mass, Real::load(a.fy + i) * inv_mass, Real::load(a.fz + i) * inv_mass - gravity};
    const V v{Real::load(a.vx + i), Real::load(a.vy + i), Real::load(a.vz + i)};
    const V r{select(valid, Real::load(a.x + i) + dt * (v.x + half_dt * f.x), zero),
              select(valid, Real::load(a.y + i) + dt * (v.y + half_dt * f.y), zero),
              select(valid, Real::load(a.z + i) + dt * (v.z + half_dt * f.z), zero)};
    r.x.store(a.x + i), r.y.store(a.y + i), r.z.store(a.z + i);
    Real::store_records(a.records + 4 * i, r.x, r.y, r.z, Real::load(a.radius + i));
    select(valid, v.x + dt * f.x, zero).store(a.vx + i);
    select(valid, v.y + dt * f.y, zero).store(a.vy + i);
    select(valid, v.z + dt * f.z, zero).store(a.vz + i);
    (Real::load(a.wx + i) + dt * Real::load(a.tx + i) * inv_inertia).store(a.wx + i);
    (Real::load(a.wy + i) + dt * Real::load(a.ty + i) * inv_inertia).store(a.wy + i);
    (Real::load(a.wz + i) + dt * Real::load(a.tz + i) * inv_inertia).store(a.wz + i);
  }
  const Real infinity(__builtin_huge_val()), largest_coordinate(__DBL_MAX__), largest_radius(a.largest_radius);
  const Real shift_x(a.shift[0]), shift_y(a.shift[1]), shift_z(a.shift[2]);
  Real low_x = infinity, low_y = infinity, low_z = infinity, high_x = -infinity, high_y = -infinity,
       high_z = -infinity, farthest = zero, reach_sum = zero;
  std::int64_t outside = 0, near_walls = 0;
  for (std::int64_t i = 0; i < a.count; i += width) {
    const Mask valid = valid_lanes(i);
    const V r{Real::load(a.x + i), Real::load(a.y + i), Real::load(a.z + i)};
    const Real radius = Real::load(a.radius + i);
    // The rows' set-up, for a grain without neighbours: the count and the
    // reach, which the rows would test against.
    const Real neighbours = Real::load_int32(a.counts + i), reach = radius + largest_radius;
    reach_sum = reach_sum + select(neighbours > zero, reach * reach, zero);
    // The nearest wall of the box (per axis, as the kernel's innermost
    // planes), the check for grains behind one or not finite, and the test
    // that rules out every wall for the vector.
    const Real nearest = fmin(fmin(fmin(r.x - zero, box - r.x), fmin(r.y - zero, box - r.y)), fmin(r.z - zero, box - r.z));
    outside += count(and_not(valid, (fabs(r.x + r.y + r.z) <= largest_coordinate) & (nearest >= zero)));
    near_walls += any(valid & (nearest < radius)) ? 1 : 0;
    // The half-kick, with no contact force: F(t + dt) = 0.
    const V force{zero, zero, zero}, torque{zero, zero, zero};
    const Real inv_mass = Real::load(a.inv_mass + i), inv_inertia = Real::load(a.inv_inertia + i);
    const V force_before{Real::load(a.fx + i), Real::load(a.fy + i), Real::load(a.fz + i)};
    const V torque_before{Real::load(a.tx + i), Real::load(a.ty + i), Real::load(a.tz + i)};
    const V v = V{Real::load(a.vx + i), Real::load(a.vy + i), Real::load(a.vz + i)} + (half_dt * inv_mass) * (force - force_before);
    const V w = V{Real::load(a.wx + i), Real::load(a.wy + i), Real::load(a.wz + i)} + (half_dt * inv_inertia) * (torque - torque_before);
    v.x.store(a.vx_kicked + i), v.y.store(a.vy_kicked + i), v.z.store(a.vz_kicked + i);
    w.x.store(a.wx_kicked + i), w.y.store(a.wy_kicked + i), w.z.store(a.wz_kicked + i);
    force.x.store(a.fx + i), force.y.store(a.fy + i), force.z.store(a.fz + i);
    torque.x.store(a.tx + i), torque.y.store(a.ty + i), torque.z.store(a.tz + i);
    // The list criterion after the next drift, as the kernel's.
    const Real ax = force.x * inv_mass, ay = force.y * inv_mass, az = force.z * inv_mass - gravity;
    const Real dx = r.x + dt * (v.x + half_dt * ax) - Real::load(a.reference_x + i);
    const Real dy = r.y + dt * (v.y + half_dt * ay) - Real::load(a.reference_y + i);
    const Real dz = r.z + dt * (v.z + half_dt * az) - Real::load(a.reference_z + i);
    low_x = fmin(low_x, select(valid, dx, infinity)), high_x = fmax(high_x, select(valid, dx, -infinity));
    low_y = fmin(low_y, select(valid, dy, infinity)), high_y = fmax(high_y, select(valid, dy, -infinity));
    low_z = fmin(low_z, select(valid, dz, infinity)), high_z = fmax(high_z, select(valid, dz, -infinity));
    const Real ex = dx - shift_x, ey = dy - shift_y, ez = dz - shift_z;
    farthest = fmax(farthest, select(valid, ex * ex + ey * ey + ez * ez, zero));
  }
  return smallest(low_x) + smallest(low_y) + smallest(low_z) + largest(high_x) + largest(high_y) + largest(high_z) +
         largest(farthest) + sum(reach_sum) + static_cast<double>(outside + near_walls);
}

}  // namespace pdem::layout_study
