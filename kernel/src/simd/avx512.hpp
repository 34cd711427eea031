// SPDX-License-Identifier: MIT
#pragma once
// Eight doubles in an AVX-512 register, with the operations the contact law
// (contact_law.hpp) and the vector passes (simd_kernels.hpp) use. Include
// only in translation units compiled for AVX-512 (-mavx512f).

#include <immintrin.h>

#include <cstdint>

namespace pdem::simd_avx512 {

struct Mask {
  __mmask8 bits;
  friend Mask operator&(Mask a, Mask b) { return {static_cast<__mmask8>(a.bits & b.bits)}; }
  friend Mask operator|(Mask a, Mask b) { return {static_cast<__mmask8>(a.bits | b.bits)}; }
};

// Eight slots, one per lane (merging contact rows blends them).
struct Index {
  __m256i v;
  static Index load(const std::int32_t* p) { return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))}; }
};
inline Index select(Mask m, Index if_true, Index if_false) {
  return {_mm512_castsi512_si256(_mm512_mask_blend_epi32(static_cast<__mmask16>(m.bits),
                                                         _mm512_castsi256_si512(if_false.v),
                                                         _mm512_castsi256_si512(if_true.v)))};
}
inline Mask and_not(Mask a, Mask b) { return {static_cast<__mmask8>(a.bits & ~b.bits)}; }  // a and not b
inline int count(Mask m) { return __builtin_popcount(m.bits); }

struct Real {
  static constexpr int width = 8;
  // The vector pass merges contact rows (simd_kernels.hpp), their slots held in an Index.
  static constexpr bool merges_contact_rows = true;
  using Index = simd_avx512::Index;
  __m512d v;
  Real() = default;
  Real(__m512d x) : v(x) {}
  explicit Real(double x) : v(_mm512_set1_pd(x)) {}
  static Real gather(const double* base, Index index) {
    // The masked form with a defined source (the plain one trips GCC 12's
    // maybe-uninitialized warning).
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, index.v, base, 8);
  }
  static Real gather(const double* base, const std::int32_t* index) { return gather(base, Index::load(index)); }
  static Real load(const double* p) { return _mm512_loadu_pd(p); }
  static Real load_int32(const std::int32_t* p) {
    return _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static Real lane_index() { return _mm512_set_pd(7, 6, 5, 4, 3, 2, 1, 0); }
  // The records (4 doubles: x, y, z, r; simd_kernels.hpp) of slots index[0..7],
  // as four vectors: eight 256-bit loads transposed in registers, in place of
  // four gathers (which Zen 4 runs several times slower than loads).
  static void load_records(const double* records, const std::int32_t* index, Real& x, Real& y, Real& z, Real& r) {
    auto pair = [&](int low, int high) {  // [record low | record high]
      return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(records + 4 * index[low])),
                                _mm256_loadu_pd(records + 4 * index[high]), 1);
    };
    const __m512d r02 = pair(0, 2), r13 = pair(1, 3), r46 = pair(4, 6), r57 = pair(5, 7);
    const __m512d xz_0123 = _mm512_unpacklo_pd(r02, r13), yr_0123 = _mm512_unpackhi_pd(r02, r13);
    const __m512d xz_4567 = _mm512_unpacklo_pd(r46, r57), yr_4567 = _mm512_unpackhi_pd(r46, r57);
    x = _mm512_shuffle_f64x2(xz_0123, xz_4567, 0x88), z = _mm512_shuffle_f64x2(xz_0123, xz_4567, 0xdd);
    y = _mm512_shuffle_f64x2(yr_0123, yr_4567, 0x88), r = _mm512_shuffle_f64x2(yr_0123, yr_4567, 0xdd);
  }
  // The inverse: lanes 0..7 of x, y, z, r as the records at records[4 k] (all eight lanes).
  static void store_records(double* records, Real x, Real y, Real z, Real r) {
    const __m512d xy_even = _mm512_unpacklo_pd(x.v, y.v), xy_odd = _mm512_unpackhi_pd(x.v, y.v);
    const __m512d zr_even = _mm512_unpacklo_pd(z.v, r.v), zr_odd = _mm512_unpackhi_pd(z.v, r.v);
    const __m512i first = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0), second = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
    const __m512d r02 = _mm512_permutex2var_pd(xy_even, first, zr_even), r46 = _mm512_permutex2var_pd(xy_even, second, zr_even);
    const __m512d r13 = _mm512_permutex2var_pd(xy_odd, first, zr_odd), r57 = _mm512_permutex2var_pd(xy_odd, second, zr_odd);
    _mm256_storeu_pd(records + 0, _mm512_castpd512_pd256(r02)), _mm256_storeu_pd(records + 8, _mm512_extractf64x4_pd(r02, 1));
    _mm256_storeu_pd(records + 4, _mm512_castpd512_pd256(r13)), _mm256_storeu_pd(records + 12, _mm512_extractf64x4_pd(r13, 1));
    _mm256_storeu_pd(records + 16, _mm512_castpd512_pd256(r46)), _mm256_storeu_pd(records + 24, _mm512_extractf64x4_pd(r46, 1));
    _mm256_storeu_pd(records + 20, _mm512_castpd512_pd256(r57)), _mm256_storeu_pd(records + 28, _mm512_extractf64x4_pd(r57, 1));
  }
  // The first `lanes` lanes, 0 <= lanes <= width.
  static Mask first(int lanes) { return {static_cast<__mmask8>((1u << lanes) - 1u)}; }
  void store(double* p) const { _mm512_storeu_pd(p, v); }
};

inline Real operator+(Real a, Real b) { return _mm512_add_pd(a.v, b.v); }
inline Real operator-(Real a, Real b) { return _mm512_sub_pd(a.v, b.v); }
inline Real operator*(Real a, Real b) { return _mm512_mul_pd(a.v, b.v); }
inline Real operator/(Real a, Real b) { return _mm512_div_pd(a.v, b.v); }
inline Real operator-(Real a) { return _mm512_sub_pd(_mm512_setzero_pd(), a.v); }
inline Mask operator>(Real a, Real b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask operator<(Real a, Real b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask operator>=(Real a, Real b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }
inline Mask operator<=(Real a, Real b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)}; }
inline Real sqrt(Real a) { return _mm512_sqrt_pd(a.v); }
inline Real fmax(Real a, Real b) { return _mm512_max_pd(a.v, b.v); }
inline Real fmin(Real a, Real b) { return _mm512_min_pd(a.v, b.v); }
inline Real fabs(Real a) { return _mm512_abs_pd(a.v); }
// Rounded to the nearest integer, ties to even (as nearbyint in the default rounding mode).
inline Real nearest_integer(Real a) { return _mm512_roundscale_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
inline Real select(Mask m, Real if_true, Real if_false) { return _mm512_mask_blend_pd(m.bits, if_false.v, if_true.v); }
inline bool any(Mask m) { return m.bits != 0; }
inline bool none(Mask m) { return m.bits == 0; }
// 1/sqrt(x), x > 0: the 14-bit estimate and two Newton steps y (3 - x y^2)/2
// (relative error 2^-14 -> 2^-27 -> 2^-54, then a few ulp of rounding), in
// place of a square root and a division, which share one slow unit.
inline Real inverse_sqrt(Real x) {
  const __m512d half = _mm512_set1_pd(0.5), three = _mm512_set1_pd(3.0);
  __m512d y = _mm512_rsqrt14_pd(x.v);
  for (int step = 0; step < 2; ++step)
    y = _mm512_mul_pd(_mm512_mul_pd(half, y), _mm512_fnmadd_pd(_mm512_mul_pd(x.v, y), y, three));
  return y;
}
inline double sum(Real a) { return _mm512_reduce_add_pd(a.v); }
inline double smallest(Real a) { return _mm512_reduce_min_pd(a.v); }
inline double largest(Real a) { return _mm512_reduce_max_pd(a.v); }

}  // namespace pdem::simd_avx512
