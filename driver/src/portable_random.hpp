// SPDX-License-Identifier: MIT
#pragma once
// Random numbers that are the same on every platform. std::mt19937_64's
// output is fixed by the C++ standard, but the distributions and
// std::shuffle are not: each standard library draws from it in its own way,
// so the grains a seed places would differ between libstdc++, libc++ and
// MSVC. These are written out here, with the algorithms libstdc++ (GCC 12)
// uses, so that the grains are those pdem has always placed with GCC and
// the same everywhere else (tests/test_portable_random.cpp checks both).

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace pdem::damper {

// Uniform in [a, b): one draw x, u = x / 2^64 (below 1), then a + u (b - a).
inline double uniform_real(std::mt19937_64& g, double a, double b) {
  double u = static_cast<double>(g()) * 0x1p-64;
  if (u >= 1.0) u = 0x1.fffffffffffffp-1;  // x within 2^10 of 2^64 rounds up to 2^64
  return u * (b - a) + a;
}

// The 128-bit product a b as (high, low) 64-bit halves, in plain 64-bit
// arithmetic (not every compiler has a 128-bit integer).
inline std::pair<std::uint64_t, std::uint64_t> multiply_wide(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_low = a & 0xffffffffu, a_high = a >> 32, b_low = b & 0xffffffffu, b_high = b >> 32;
  const std::uint64_t low_low = a_low * b_low, high_low = a_high * b_low, low_high = a_low * b_high;
  const std::uint64_t cross = (low_low >> 32) + (high_low & 0xffffffffu) + low_high;
  return {a_high * b_high + (high_low >> 32) + (cross >> 32), (cross << 32) | (low_low & 0xffffffffu)};
}

// Uniform in [0, range) for range >= 1: Lemire's multiply-and-reject, the
// high half of x range for a draw x whose low half is not in the biased band.
inline std::uint64_t uniform_below(std::mt19937_64& g, std::uint64_t range) {
  auto product = multiply_wide(g(), range);
  if (product.second < range) {
    const std::uint64_t threshold = (0 - range) % range;
    while (product.second < threshold) product = multiply_wide(g(), range);
  }
  return product.first;
}

// Fisher-Yates from the front, two swap positions from one draw where the
// pair's range fits (the vectors here hold at most 10^8 entries, so it always does).
template <class T>
void shuffle(std::vector<T>& v, std::mt19937_64& g) {
  const std::uint64_t n = v.size();
  if (n < 2) return;
  std::uint64_t i = 1;
  if (n % 2 == 0) std::swap(v[i++], v[uniform_below(g, 2)]);
  while (i != n) {
    const std::uint64_t first = i + 1;  // positions 0..i for element i, 0..i+1 for element i+1
    const std::uint64_t x = uniform_below(g, first * (first + 1));
    std::swap(v[i], v[x / (first + 1)]);
    ++i;
    std::swap(v[i], v[x % (first + 1)]);
    ++i;
  }
}

}  // namespace pdem::damper
