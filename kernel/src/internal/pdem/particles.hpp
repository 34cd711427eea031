// SPDX-License-Identifier: MIT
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

struct ParticleArrays {
  AlignedArray<double> x, y, z;     // position, m
  AlignedArray<double> vx, vy, vz;  // velocity, m/s
  AlignedArray<double> wx, wy, wz;  // angular velocity, rad/s
  AlignedArray<double> fx, fy, fz;  // contact force at the latest evaluation, N
  AlignedArray<double> tx, ty, tz;  // contact torque at the latest evaluation, N m
  AlignedArray<double> radius, mass, inv_mass, inv_inertia;
  AlignedArray<std::int32_t> id;
  // The force pass writes v(t + dt) and w(t + dt) here, since the forces on
  // later grains still need every grain's predicted velocity; then
  // swap_in_kicked() makes them current. Scratch between passes (not permuted).
  AlignedArray<double> vx_kicked, vy_kicked, vz_kicked, wx_kicked, wy_kicked, wz_kicked;
  // Each slot's x, y, z and radius side by side, 32 bytes, for the vector
  // pass's distance tests, which load a neighbour's record whole
  // (simd_kernels.hpp). Scratch too: each vector pass writes the grains'
  // records before it reads them. Sized to the padded length, since the
  // list's padding lanes of the last group hold slots past the last grain
  // (their own), whose records are loaded and masked off: zero there.
  AlignedArray<double> position_records;

  std::size_t size() const { return x.size(); }
  // Heap memory, bytes: 19 state arrays, 6 kicked velocities, the position
  // records, the scratch of the reorder, and the ids. (A reorder swaps buffers between arrays, so each
  // is counted by its own capacity.) The ledger needs no per-grain storage:
  // the force pass books it as it goes.
  std::size_t memory_bytes() const {
    std::size_t doubles = scratch_.padded_size() + position_records.padded_size();
    for (const AlignedArray<double>* a :
         {&x,           &y,         &z,         &vx,        &vy,        &vz,        &wx,       &wy,   &wz,
          &fx,          &fy,        &fz,        &tx,        &ty,        &tz,        &radius,   &mass, &inv_mass,
          &inv_inertia, &vx_kicked, &vy_kicked, &vz_kicked, &wx_kicked, &wy_kicked, &wz_kicked})
      doubles += a->padded_size();
    return doubles * sizeof(double) + (id.padded_size() + id_scratch_.padded_size()) * sizeof(std::int32_t);
  }

  template <class Visitor>
  void for_each_real_array(Visitor&& visit) {
    for (AlignedArray<double>* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                                    &mass, &inv_mass, &inv_inertia})
      visit(*a);
  }

  void resize(std::size_t n) {
    for_each_real_array([n](AlignedArray<double>& a) { a.resize(n); });
    for (AlignedArray<double>* a : {&vx_kicked, &vy_kicked, &vz_kicked, &wx_kicked, &wy_kicked, &wz_kicked})
      a->resize(n);
    // Every slot of the last group, padding lanes included, which the loads read (masked off).
    position_records.resize(4 * padded_length(n));
    id.resize(n);
  }

  void reserve(std::size_t n) {
    for_each_real_array([n](AlignedArray<double>& a) { a.reserve(n); });
    for (AlignedArray<double>* a : {&vx_kicked, &vy_kicked, &vz_kicked, &wx_kicked, &wy_kicked, &wz_kicked})
      a->reserve(n);
    position_records.reserve(4 * padded_length(n));
    id.reserve(n);
  }

  // After a force pass with the kick: the kicked velocities (and spins) become current.
  void swap_in_kicked(bool spin) {
    vx.swap(vx_kicked), vy.swap(vy_kicked), vz.swap(vz_kicked);
    if (spin) wx.swap(wx_kicked), wy.swap(wy_kicked), wz.swap(wz_kicked);
  }

  // Reorders every array so that new slot s holds what old slot order[s] held.
  void permute(const std::vector<std::int32_t>& order);

 private:
  AlignedArray<double> scratch_;
  AlignedArray<std::int32_t> id_scratch_;
};

}  // namespace pdem
