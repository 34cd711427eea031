// The vector grain-grain kernels for AVX2 (compiled with -mavx2 -mfma).
#include "simd/avx2.hpp"
#include "simd_forces.hpp"

namespace pdem {

GrainKernel select_avx2_grain_kernel(bool damping, bool tangential, bool ledger) {
  return select_grain_kernel<simd_avx2::Real>(damping, tangential, ledger);
}

}  // namespace pdem
