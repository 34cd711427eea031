// SPDX-License-Identifier: MIT
#pragma once
// A merged contact row (simd_kernels.hpp): contact rows of a group whose
// touching lanes are disjoint, blended by mask into one row for the contact
// law. A template over the vector type only, like everything the vector
// passes call (simd_kernels.hpp says why).

#include <utility>

#include "pdem/vec3.hpp"

namespace pdem {

template <class Real>
struct MergedContactRow {
  using Mask = decltype(Real::first(0));
  using Index = typename Real::Index;

  Mask lanes = Real::first(0);  // the lanes that hold a contact
  Index index{};                // j's slots
  Vec3<Real> separation{Real(0.0), Real(0.0), Real(0.0)};  // r_i - r_j
  Real distance_squared = Real(0.0), radius_j = Real(0.0);

  // Takes a row's touching lanes, none of which this row holds yet.
  void take(Mask touching, Index row_index, const Vec3<Real>& row_separation, Real row_distance_squared,
            Real row_radius_j) {
    index = select(touching, row_index, index);
    separation = {select(touching, row_separation.x, separation.x), select(touching, row_separation.y, separation.y),
                  select(touching, row_separation.z, separation.z)};
    distance_squared = select(touching, row_distance_squared, distance_squared);
    radius_j = select(touching, row_radius_j, radius_j);
    lanes = lanes | touching;
  }

  // Hands this row to the law through the arguments, and starts the next
  // merged row from the row they held (whose slots are next_index).
  void exchange(Mask& touching, Index& law_index, Vec3<Real>& row_separation, Real& row_distance_squared,
                Real& row_radius_j, Index next_index) {
    std::swap(touching, lanes), std::swap(row_separation, separation);
    std::swap(row_distance_squared, distance_squared), std::swap(row_radius_j, radius_j);
    law_index = index;
    index = next_index;
  }
};

}  // namespace pdem
