// The vector grain-grain kernels for AVX-512 (compiled with -mavx512f -mavx512dq).
#include "simd/avx512.hpp"
#include "simd_forces.hpp"

namespace pdem {

GrainKernel select_avx512_grain_kernel(bool damping, bool tangential, bool ledger) {
  return select_grain_kernel<simd_avx512::Real>(damping, tangential, ledger);
}

}  // namespace pdem
