// The vector passes for AVX512 (compiled for it: kernel/CMakeLists.txt).
#include "simd/avx512.hpp"
#include "simd_kernels.hpp"

namespace pdem {

VectorKernels select_avx512_kernels(bool damping, bool tangential, bool ledger) {
  return select_vector_kernels<simd_avx512::Real>(damping, tangential, ledger);
}

}  // namespace pdem
