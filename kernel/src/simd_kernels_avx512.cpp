// SPDX-License-Identifier: MIT
// The vector pass for AVX512 (compiled for it: kernel/CMakeLists.txt).
#include "simd/avx512.hpp"
#include "simd_kernels.hpp"

namespace pdem {

VectorKernel select_avx512_kernel(bool damping, bool tangential, bool ledger) {
  return select_vector_kernel<simd_avx512::Real>(damping, tangential, ledger);
}

}  // namespace pdem
