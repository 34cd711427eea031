// The vector passes for AVX2 (compiled for it: kernel/CMakeLists.txt).
#include "simd/avx2.hpp"
#include "simd_kernels.hpp"

namespace pdem {

VectorKernels select_avx2_kernels(bool damping, bool tangential, bool ledger) {
  return select_vector_kernels<simd_avx2::Real>(damping, tangential, ledger);
}

}  // namespace pdem
