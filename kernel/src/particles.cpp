#include "pdem/particles.hpp"

namespace pdem {

void ParticleArrays::permute(const std::vector<std::int32_t>& order) {
  const std::size_t n = size();
  AlignedArray<double> scratch(n);
  for_each_real_array([&](AlignedArray<double>& a) {
    for (std::size_t s = 0; s < n; ++s) scratch[s] = a[order[s]];
    a.swap(scratch);
  });
  AlignedArray<std::int32_t> ids(n);
  for (std::size_t s = 0; s < n; ++s) ids[s] = id[order[s]];
  id.swap(ids);
}

}  // namespace pdem
