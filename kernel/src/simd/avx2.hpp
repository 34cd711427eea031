// SPDX-License-Identifier: MIT
#pragma once
// Four doubles in an AVX2 register, with the operations the contact law
// (contact_law.hpp) and the vector passes (simd_kernels.hpp) use. Include
// only in translation units compiled for AVX2 (-mavx2).

#include <immintrin.h>

#include <cstdint>

namespace pdem::simd_avx2 {

struct Mask {
  __m256d bits;  // all ones or all zeros per lane
  friend Mask operator&(Mask a, Mask b) { return {_mm256_and_pd(a.bits, b.bits)}; }
};
inline Mask and_not(Mask a, Mask b) { return {_mm256_andnot_pd(b.bits, a.bits)}; }  // a and not b
inline int count(Mask m) { return __builtin_popcount(static_cast<unsigned>(_mm256_movemask_pd(m.bits))); }

struct Real {
  static constexpr int width = 4;
  // The vector pass takes contact rows one by one (simd_kernels.hpp), and a
  // gather reads a row's slots where they are.
  static constexpr bool merges_contact_rows = false;
  using Index = const std::int32_t*;
  __m256d v;
  Real() = default;
  Real(__m256d x) : v(x) {}
  explicit Real(double x) : v(_mm256_set1_pd(x)) {}
  static Real gather(const double* base, const std::int32_t* index) {
    // The masked form with a defined source (the plain one trips GCC 12's
    // maybe-uninitialized warning).
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(index)),
                                    all, 8);
  }
  static Real load(const double* p) { return _mm256_loadu_pd(p); }
  static Real load_int32(const std::int32_t* p) {
    return _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static Real lane_index() { return _mm256_set_pd(3.0, 2.0, 1.0, 0.0); }
  // The records (4 doubles: x, y, z, r; simd_kernels.hpp) of slots index[0..3],
  // as four vectors: four 256-bit loads transposed in registers, in place of four gathers.
  static void load_records(const double* records, const std::int32_t* index, Real& x, Real& y, Real& z, Real& r) {
    const __m256d r0 = _mm256_loadu_pd(records + 4 * index[0]), r1 = _mm256_loadu_pd(records + 4 * index[1]);
    const __m256d r2 = _mm256_loadu_pd(records + 4 * index[2]), r3 = _mm256_loadu_pd(records + 4 * index[3]);
    const __m256d xz_01 = _mm256_unpacklo_pd(r0, r1), yr_01 = _mm256_unpackhi_pd(r0, r1);
    const __m256d xz_23 = _mm256_unpacklo_pd(r2, r3), yr_23 = _mm256_unpackhi_pd(r2, r3);
    x = _mm256_permute2f128_pd(xz_01, xz_23, 0x20), z = _mm256_permute2f128_pd(xz_01, xz_23, 0x31);
    y = _mm256_permute2f128_pd(yr_01, yr_23, 0x20), r = _mm256_permute2f128_pd(yr_01, yr_23, 0x31);
  }
  // The inverse: lanes 0..3 of x, y, z, r as the records at records[4 k] (all four lanes).
  static void store_records(double* records, Real x, Real y, Real z, Real r) {
    const __m256d xy_even = _mm256_unpacklo_pd(x.v, y.v), xy_odd = _mm256_unpackhi_pd(x.v, y.v);
    const __m256d zr_even = _mm256_unpacklo_pd(z.v, r.v), zr_odd = _mm256_unpackhi_pd(z.v, r.v);
    _mm256_storeu_pd(records + 0, _mm256_permute2f128_pd(xy_even, zr_even, 0x20));
    _mm256_storeu_pd(records + 4, _mm256_permute2f128_pd(xy_odd, zr_odd, 0x20));
    _mm256_storeu_pd(records + 8, _mm256_permute2f128_pd(xy_even, zr_even, 0x31));
    _mm256_storeu_pd(records + 12, _mm256_permute2f128_pd(xy_odd, zr_odd, 0x31));
  }
  // The first `lanes` lanes, 0 <= lanes <= width.
  static Mask first(int lanes) { return {_mm256_cmp_pd(lane_index().v, _mm256_set1_pd(lanes), _CMP_LT_OQ)}; }
  void store(double* p) const { _mm256_storeu_pd(p, v); }
};

inline Real operator+(Real a, Real b) { return _mm256_add_pd(a.v, b.v); }
inline Real operator-(Real a, Real b) { return _mm256_sub_pd(a.v, b.v); }
inline Real operator*(Real a, Real b) { return _mm256_mul_pd(a.v, b.v); }
inline Real operator/(Real a, Real b) { return _mm256_div_pd(a.v, b.v); }
inline Real operator-(Real a) { return _mm256_sub_pd(_mm256_setzero_pd(), a.v); }
inline Mask operator>(Real a, Real b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask operator<(Real a, Real b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask operator>=(Real a, Real b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
inline Mask operator<=(Real a, Real b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
inline Real sqrt(Real a) { return _mm256_sqrt_pd(a.v); }
inline Real fmax(Real a, Real b) { return _mm256_max_pd(a.v, b.v); }
inline Real fmin(Real a, Real b) { return _mm256_min_pd(a.v, b.v); }
inline Real fabs(Real a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
// Rounded to the nearest integer, ties to even (as nearbyint in the default rounding mode).
inline Real nearest_integer(Real a) { return _mm256_round_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
inline Real select(Mask m, Real if_true, Real if_false) { return _mm256_blendv_pd(if_false.v, if_true.v, m.bits); }
inline bool any(Mask m) { return _mm256_movemask_pd(m.bits) != 0; }
inline bool none(Mask m) { return _mm256_movemask_pd(m.bits) == 0; }
// 1/sqrt(x), correctly rounded steps (AVX2 has no double-precision estimate).
inline Real inverse_sqrt(Real x) { return _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(x.v)); }
inline double sum(Real a) {
  const __m128d pair = _mm_add_pd(_mm256_castpd256_pd128(a.v), _mm256_extractf128_pd(a.v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(pair, _mm_unpackhi_pd(pair, pair)));
}
inline double smallest(Real a) {
  const __m128d pair = _mm_min_pd(_mm256_castpd256_pd128(a.v), _mm256_extractf128_pd(a.v, 1));
  return _mm_cvtsd_f64(_mm_min_sd(pair, _mm_unpackhi_pd(pair, pair)));
}
inline double largest(Real a) {
  const __m128d pair = _mm_max_pd(_mm256_castpd256_pd128(a.v), _mm256_extractf128_pd(a.v, 1));
  return _mm_cvtsd_f64(_mm_max_sd(pair, _mm_unpackhi_pd(pair, pair)));
}

}  // namespace pdem::simd_avx2
