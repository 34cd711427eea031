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

}  // namespace pdem::layout_study
