#pragma once
// Structure-of-arrays particle storage: one 64-byte aligned, SIMD-padded array
// per component, the layout the vectorised kernels gather from. Slots are
// reordered by cell at each neighbour-list build; `id` maps a slot back to the
// caller's stable particle id.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "pdem/aligned_array.hpp"

namespace pdem {

// Per-grain contact forces split by ledger channel (PHYSICS.md section 4), at
// the latest evaluation, so that the work of each channel over a step is
// booked exactly as the integrator applies it (integrator.hpp, kick).
struct LedgerChannels {
  AlignedArray<double> collision_grain_x, collision_grain_y, collision_grain_z;  // (F_n - F_el) n
  AlignedArray<double> friction_grain_x, friction_grain_y, friction_grain_z;     // F_t
  AlignedArray<double> friction_torque_grain_x, friction_torque_grain_y, friction_torque_grain_z;
  AlignedArray<double> collision_wall_x, collision_wall_y, collision_wall_z;
  AlignedArray<double> friction_wall_x, friction_wall_y, friction_wall_z;
  // The torque from walls is the total torque minus friction_torque_grain.

  template <class Visitor>
  void for_each_array(Visitor&& visit) {
    for (AlignedArray<double>* a :
         {&collision_grain_x, &collision_grain_y, &collision_grain_z, &friction_grain_x, &friction_grain_y,
          &friction_grain_z, &friction_torque_grain_x, &friction_torque_grain_y, &friction_torque_grain_z,
          &collision_wall_x, &collision_wall_y, &collision_wall_z, &friction_wall_x, &friction_wall_y,
          &friction_wall_z})
      visit(*a);
  }
};

struct ParticleArrays {
  AlignedArray<double> x, y, z;        // position, m
  AlignedArray<double> vx, vy, vz;     // velocity, m/s
  AlignedArray<double> wx, wy, wz;     // angular velocity, rad/s
  AlignedArray<double> fx, fy, fz;     // contact force at the latest evaluation, N
  AlignedArray<double> tx, ty, tz;     // contact torque at the latest evaluation, N m
  AlignedArray<double> fx_prev, fy_prev, fz_prev;  // contact force one evaluation earlier
  AlignedArray<double> tx_prev, ty_prev, tz_prev;  // contact torque one evaluation earlier
  AlignedArray<double> radius, mass, inv_mass, inv_inertia;
  AlignedArray<std::int32_t> id;
  // Present (sized like the rest) only when the energy ledger is on.
  LedgerChannels channels;
  bool has_channels = false;

  std::size_t size() const { return x.size(); }
  // Heap memory, bytes: every array has the same padded length (they are
  // resized together); 25 state arrays, 15 ledger channels, one scratch.
  std::size_t memory_bytes() const {
    const std::size_t real_arrays = 25 + (has_channels ? 15 : 0) + 1;
    return real_arrays * x.padded_size() * sizeof(double) + 2 * id.padded_size() * sizeof(std::int32_t);
  }

  template <class Visitor>
  void for_each_real_array(Visitor&& visit) {
    for (AlignedArray<double>* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz,
                                    &fx_prev, &fy_prev, &fz_prev, &tx_prev, &ty_prev, &tz_prev, &radius,
                                    &mass, &inv_mass, &inv_inertia})
      visit(*a);
    if (has_channels) channels.for_each_array(visit);
  }

  void resize(std::size_t n) {
    for_each_real_array([n](AlignedArray<double>& a) { a.resize(n); });
    id.resize(n);
  }

  // The current force arrays become the previous ones (before a new evaluation).
  void rotate_forces() {
    fx.swap(fx_prev), fy.swap(fy_prev), fz.swap(fz_prev);
    tx.swap(tx_prev), ty.swap(ty_prev), tz.swap(tz_prev);
  }

  // Reorders every array so that new slot s holds what old slot order[s] held.
  void permute(const std::vector<std::int32_t>& order);

 private:
  AlignedArray<double> scratch_;
  AlignedArray<std::int32_t> id_scratch_;
};

}  // namespace pdem
