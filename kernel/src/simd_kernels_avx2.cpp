// SPDX-License-Identifier: MIT
// The vector pass for AVX2 (compiled for it: kernel/CMakeLists.txt).
#include "simd/avx2.hpp"
#include "simd_kernels.hpp"

namespace pdem {

VectorKernel select_avx2_kernel(bool damping, bool tangential, bool ledger) {
  return select_vector_kernel<simd_avx2::Real>(damping, tangential, ledger);
}

}  // namespace pdem
