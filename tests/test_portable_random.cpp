// SPDX-License-Identifier: MIT
// Grain placement draws through portable_random.hpp, so that a seed places
// the same grains on every platform: the draws are checked against values
// recorded once (they must never change), and, built with libstdc++, against
// its own distributions, whose algorithms they copy (the grains pdem placed
// before, with GCC, stay the same).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "portable_random.hpp"

namespace {

using pdem::damper::shuffle;
using pdem::damper::uniform_below;
using pdem::damper::uniform_real;

TEST(PortableRandom, DrawsTheRecordedValues) {
  std::mt19937_64 g(1);
  // std::mt19937_64(1)'s first output is fixed by the standard.
  EXPECT_EQ(std::mt19937_64(1)(), 2469588189546311528u);
  EXPECT_DOUBLE_EQ(uniform_real(g, -1.0, 1.0), 2.0 * (2469588189546311528.0 / 18446744073709551616.0) - 1.0);
  std::vector<int> v(25);
  std::iota(v.begin(), v.end(), 0);
  std::mt19937_64 h(7);
  shuffle(v, h);
  const std::vector<int> recorded{11, 9, 1, 4, 17, 0, 16, 24, 12, 14, 6, 18, 2, 5, 23, 8, 21, 10, 13, 15, 7, 3, 19, 22, 20};
  EXPECT_EQ(v, recorded);
  std::mt19937_64 k(3);
  EXPECT_EQ(uniform_below(k, 1000), 558u);
}

TEST(PortableRandom, StaysWithinItsRanges) {
  std::mt19937_64 g(11);
  for (int k = 0; k < 100000; ++k) {
    const double u = uniform_real(g, -1.0, 1.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(uniform_below(g, 3), 3u);
  }
  for (std::size_t n = 0; n < 40; ++n) {
    std::vector<std::size_t> v(n);
    std::iota(v.begin(), v.end(), 0);
    shuffle(v, g);
    std::sort(v.begin(), v.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(v[i], i);  // a permutation
  }
}

#ifdef __GLIBCXX__
TEST(PortableRandom, MatchesLibstdcxxDrawForDraw) {
  for (std::uint64_t seed : {1u, 2u, 3u, 12345u}) {
    std::mt19937_64 a(seed), b(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(uniform_real(a, -1.0, 1.0), unit(b));
    for (std::size_t n = 1; n < 400; n += 7) {
      std::vector<std::int64_t> x(n), y(n);
      std::iota(x.begin(), x.end(), 0);
      std::iota(y.begin(), y.end(), 0);
      shuffle(x, a);
      std::shuffle(y.begin(), y.end(), b);
      ASSERT_EQ(x, y) << "n = " << n;
    }
  }
}
#endif

}  // namespace
