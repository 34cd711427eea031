#pragma once
// The vectorised grain-grain force loop: for each grain i, its neighbours j
// in the full list are taken Real::width at a time, their data gathered from
// the structure-of-arrays, non-contacts masked off, and the contact law
// (contact_law.hpp, the same expressions as the scalar kernel) evaluated in
// every lane at once; the lanes are summed into grain i, which only this
// iteration writes.
//
// Included by one translation unit per instruction set, compiled for it. So
// that no function compiled for a wider instruction set can stand in for a
// shared one at link time, that code sees plain pointers only (GrainArrays)
// and calls nothing but inline functions of its own vector type.

#include <cstdint>

#include "pdem/contact_law.hpp"
#include "threading.hpp"

namespace pdem {

struct GrainArrays {
  std::int64_t count;
  const std::int32_t* offsets;
  const std::int32_t* neighbors;  // padded: reading 8 entries past any offset is safe
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *radius;
  double *fx, *fy, *fz, *tx, *ty, *tz;
  // Ledger channels, unused without the ledger: the grain-grain parts, and the
  // wall parts, which this loop clears for the wall loop to add to.
  double *collision_x, *collision_y, *collision_z, *friction_x, *friction_y, *friction_z;
  double *friction_torque_x, *friction_torque_y, *friction_torque_z;
  double *wall_collision_x, *wall_collision_y, *wall_collision_z, *wall_friction_x, *wall_friction_y, *wall_friction_z;
  double arm_fraction;
  int threads;  // OpenMP threads over grains (1: none)
};


struct GrainTotals {
  double contact_energy;
  double deepest_overlap_fraction;
  std::int64_t deepest_slot;  // -1 when no contact
};

using GrainKernel = GrainTotals (*)(const ContactParameters& law, const GrainArrays& a);

template <class Real, bool NormalDamping, bool Tangential, bool Ledger>
GrainTotals grain_forces_simd(const ContactParameters& law, const GrainArrays& a) {
  using V = Vec3<Real>;
  constexpr int width = Real::width;
  const Real arm_fraction(a.arm_fraction);
  const Real zero(0.0), one(1.0);
  // The grains [first, last): each writes only its own force and torque.
  auto grain_range = [&](std::int64_t first, std::int64_t last) {
    GrainTotals totals{0.0, 0.0, -1};
    for (std::int64_t i = first; i < last; ++i) {
      const V ri{Real(a.x[i]), Real(a.y[i]), Real(a.z[i])};
      const Real radius_i(a.radius[i]);
      V force{zero, zero, zero}, torque{zero, zero, zero}, collision{zero, zero, zero}, friction{zero, zero, zero};
      Real energy = zero, fraction = zero;
      bool touched = false;
      const std::int32_t end = a.offsets[i + 1];
      for (std::int32_t k = a.offsets[i]; k < end; k += width) {
        const std::int32_t* j = a.neighbors + k;
        const V rj{Real::gather(a.x, j), Real::gather(a.y, j), Real::gather(a.z, j)};
        const Real radius_j = Real::gather(a.radius, j);
        const V separation = ri - rj;
        const Real distance_squared = dot(separation, separation);
        const Real contact_distance = radius_i + radius_j;
        const int lanes = end - k < width ? end - k : width;
        const auto touching = Real::first(lanes) & (distance_squared < contact_distance * contact_distance);
        if (none(touching)) continue;
        touched = true;
        // Lanes without contact get a harmless unit distance and zero overlap.
        const Real distance = sqrt(select(touching, distance_squared, one));
        const V normal = (one / distance) * separation;
        const Real overlap = select(touching, contact_distance - distance, zero);
        V contact_velocity{zero, zero, zero};
        if constexpr (NormalDamping || Tangential) {
          const V vi{Real(a.vx[i]), Real(a.vy[i]), Real(a.vz[i])};
          contact_velocity = vi - V{Real::gather(a.vx, j), Real::gather(a.vy, j), Real::gather(a.vz, j)};
        }
        Real arm_i = radius_i;
        if constexpr (Tangential) {
          // The spin term is normal to n: it matters only to the tangential force.
          arm_i = radius_i - arm_fraction * overlap;
          const Real arm_j = radius_j - arm_fraction * overlap;
          const V wi{Real(a.wx[i]), Real(a.wy[i]), Real(a.wz[i])};
          const V wj{Real::gather(a.wx, j), Real::gather(a.wy, j), Real::gather(a.wz, j)};
          contact_velocity = contact_velocity - cross(arm_i * wi + arm_j * wj, normal);
        }
        const auto c = contact_response<Real, NormalDamping, Tangential>(law, overlap, normal, contact_velocity);
        const Real normal_force = select(touching, c.normal_force, zero);
        force = force + normal_force * normal;
        if constexpr (Tangential) {
          const V tangential{select(touching, c.tangential_force.x, zero), select(touching, c.tangential_force.y, zero),
                             select(touching, c.tangential_force.z, zero)};
          force = force + tangential;
          torque = torque - arm_i * cross(normal, tangential);
          friction = friction + tangential;
        }
        if constexpr (NormalDamping)
          collision = collision + (normal_force - select(touching, c.elastic_force, zero)) * normal;
        energy = energy + select(touching, c.elastic_energy, zero);
        fraction = fmax(fraction, overlap / fmin(radius_i, radius_j));
      }
      if (!touched) {  // no contact: zeros, without the horizontal sums
        a.fx[i] = a.fy[i] = a.fz[i] = 0.0;
        if constexpr (Tangential) a.tx[i] = a.ty[i] = a.tz[i] = 0.0;
        if constexpr (Ledger) {
          a.collision_x[i] = a.collision_y[i] = a.collision_z[i] = 0.0;
          a.friction_x[i] = a.friction_y[i] = a.friction_z[i] = 0.0;
          a.friction_torque_x[i] = a.friction_torque_y[i] = a.friction_torque_z[i] = 0.0;
          a.wall_collision_x[i] = a.wall_collision_y[i] = a.wall_collision_z[i] = 0.0;
          a.wall_friction_x[i] = a.wall_friction_y[i] = a.wall_friction_z[i] = 0.0;
        }
        continue;
      }
      a.fx[i] = sum(force.x), a.fy[i] = sum(force.y), a.fz[i] = sum(force.z);
      if constexpr (Tangential) a.tx[i] = sum(torque.x), a.ty[i] = sum(torque.y), a.tz[i] = sum(torque.z);
      if constexpr (Ledger) {
        a.collision_x[i] = sum(collision.x), a.collision_y[i] = sum(collision.y), a.collision_z[i] = sum(collision.z);
        a.friction_x[i] = sum(friction.x), a.friction_y[i] = sum(friction.y), a.friction_z[i] = sum(friction.z);
        a.friction_torque_x[i] = Tangential ? a.tx[i] : 0.0;
        a.friction_torque_y[i] = Tangential ? a.ty[i] : 0.0;
        a.friction_torque_z[i] = Tangential ? a.tz[i] : 0.0;
        a.wall_collision_x[i] = a.wall_collision_y[i] = a.wall_collision_z[i] = 0.0;
        a.wall_friction_x[i] = a.wall_friction_y[i] = a.wall_friction_z[i] = 0.0;
      }
      // Each pair is visited from both sides: each visit books half its energy.
      totals.contact_energy += 0.5 * sum(energy);
      const double deepest_i = largest(fraction);
      if (deepest_i > totals.deepest_overlap_fraction)
        totals.deepest_overlap_fraction = deepest_i, totals.deepest_slot = i;
    }
    return totals;
  };
  // Threads take fixed, contiguous ranges of grains and keep their own
  // totals, added in thread order: results depend on the thread count only.
  GrainTotals partial[max_threads];
  int team = 1;
  // (use_threads() written out: this code calls no shared out-of-line function.)
  const bool threaded = a.threads > 1 && a.count >= 2 * grains_per_thread_minimum;
#pragma omp parallel num_threads(a.threads < max_threads ? a.threads : max_threads) if (threaded)
  {
#pragma omp single
    team = omp_get_num_threads();
    const int thread = omp_get_thread_num();
    partial[thread] = grain_range(a.count * thread / team, a.count * (thread + 1) / team);
  }
  GrainTotals totals{0.0, 0.0, -1};
  for (int t = 0; t < team; ++t) {
    totals.contact_energy += partial[t].contact_energy;
    if (partial[t].deepest_overlap_fraction > totals.deepest_overlap_fraction)
      totals.deepest_overlap_fraction = partial[t].deepest_overlap_fraction,
      totals.deepest_slot = partial[t].deepest_slot;
  }
  return totals;
}

// The instance for the features in use, index [damping][tangential][ledger].
template <class Real>
GrainKernel select_grain_kernel(bool damping, bool tangential, bool ledger) {
  const GrainKernel table[2][2][2] = {
      {{grain_forces_simd<Real, false, false, false>, grain_forces_simd<Real, false, false, true>},
       {grain_forces_simd<Real, false, true, false>, grain_forces_simd<Real, false, true, true>}},
      {{grain_forces_simd<Real, true, false, false>, grain_forces_simd<Real, true, false, true>},
       {grain_forces_simd<Real, true, true, false>, grain_forces_simd<Real, true, true, true>}}};
  return table[damping][tangential][ledger];
}

}  // namespace pdem
