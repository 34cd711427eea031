// SPDX-License-Identifier: MIT
#pragma once
// The list-layout study (bench_list_layouts.cpp): the contact forces alone,
// with the kernel's full list and with a conflict-free half list. The force
// loops are compiled for AVX-512 in their own translation unit
// (list_layouts_avx512.cpp), and, as in the kernel (simd_kernels.hpp), see
// plain pointers and numbers only, so that nothing compiled for AVX-512 can
// stand in for code the rest of the program shares.

#include <cstdint>

#include "pdem/contact_law.hpp"

namespace pdem::layout_study {

struct GrainArrays {
  const double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *radius;
  double largest_radius;
  std::int64_t groups;  // of 8 slots
};

// The kernel's full list (neighbor_list.hpp): group g's row s is
// entries[offsets[g] + 8 s + lane], for s < rows[g], listed while s < counts[slot].
struct FullList {
  const std::int32_t *counts, *offsets, *rows, *entries;
};

// Each pair once, for its lower slot: group g's row s is entries[offsets[g] +
// 8 s + lane], for s < rows[g], listed in the lanes of masks[offsets[g] / 8 + s];
// no row names a partner twice.
struct HalfList {
  const std::int32_t *offsets, *rows, *entries;
  const std::uint8_t* masks;
};

struct Forces {
  double *fx, *fy, *fz, *tx, *ty, *tz;  // per slot, padded to a multiple of 8
};

// The contact forces and torques on every grain (all of the law's features;
// no walls): written to `out` by the full list, added to `out` (zeroed by the
// caller) by the half list.
void forces_full_list(const GrainArrays& grains, const FullList& list, const ContactParameters& law, Forces out);
void forces_half_list(const GrainArrays& grains, const HalfList& list, const ContactParameters& law, Forces out);

// The full list's distance tests alone, as the kernel's loop makes them (the
// neighbours' positions gathered, the largest-radius rule, the radii gathered
// for the rows that pass it), without the law: the count of touching lanes.
std::int64_t touching_lanes_full_list(const GrainArrays& grains, const FullList& list);

// The floor under any list layout: each touching pair once, its data side by
// side in full lanes of 8 (no list, no gathers, no scatters; count a multiple
// of 8). The law's forces and torques as row_contact evaluates them (force
// on i, torques on i and j), without the rest of a contact's work in the
// kernel (energy, overlap guard, young-contact test, ledger sums).
struct PackedPairs {
  const double *sx, *sy, *sz;  // r_i - r_j
  const double *radius_i, *radius_j;
  const double *vix, *viy, *viz, *vjx, *vjy, *vjz, *wix, *wiy, *wiz, *wjx, *wjy, *wjz;
  std::int64_t count;
};
// The sum of every force and torque component, which the caller keeps.
double law_on_packed_pairs(const PackedPairs& pairs, const ContactParameters& law);

// A floor under a step's integration in free flight, for the grains of
// `state` in a box [0, box]^3: the drift (positions, velocities, spins and
// the position records, as the kernel's Drift) and then, with no contact,
// what the kernel's pass does for each vector (its valid lanes masked): the
// rows' set-up for grains without neighbours, the nearest wall, the check
// for grains behind one, the half-kick's stores (kicked velocities and
// spins, forces and torques) and the list criterion's sums after the next
// drift, in two lean loops. Not the pass's per-group bookkeeping or the
// step's fixed cost. Returns a sum that the caller keeps.
struct FreeFlightState {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *fx, *fy, *fz, *tx, *ty, *tz;
  double *vx_kicked, *vy_kicked, *vz_kicked, *wx_kicked, *wy_kicked, *wz_kicked, *records;
  const double *radius, *inv_mass, *inv_inertia, *reference_x, *reference_y, *reference_z;
  const std::int32_t* counts;  // neighbours per grain, all zero in free flight
  std::int64_t count;
  double box, largest_radius;
  double shift[3];  // the list criterion's common translation
};
double free_flight_floor(const FreeFlightState& state, double dt);

}  // namespace pdem::layout_study
