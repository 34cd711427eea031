// SPDX-License-Identifier: MIT
#include "pdem/particles.hpp"

namespace pdem {

void ParticleArrays::permute(const std::vector<std::int32_t>& order) {
  // The scratch arrays keep their capacity: no allocation after the first build.
  const std::size_t n = size();
  scratch_.resize(n);
  for_each_real_array([&](AlignedArray<double>& a) {
    for (std::size_t s = 0; s < n; ++s) scratch_[s] = a[order[s]];
    a.swap(scratch_);
  });
  id_scratch_.resize(n);
  for (std::size_t s = 0; s < n; ++s) id_scratch_[s] = id[order[s]];
  id.swap(id_scratch_);
}

}  // namespace pdem
