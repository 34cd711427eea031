// SPDX-License-Identifier: MIT
// Memory per grain: the structure-of-arrays state, the neighbour list and the
// build scratch stay within the 400 bytes per grain the design allows, once
// the caller reserves room for its grains; and reserving changes no result.
#include <gtest/gtest.h>

#include <cmath>

#include "random_grains.hpp"

namespace {

// 1100 grains on a loose lattice (so that the count is just past a power of
// two's worth of geometric growth), stepped so that the list is built.
pdem::System lattice(bool reserve) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.08, 0.08, 0.08});
  config.gravity = 0.0;
  pdem::System system(config);
  const int count = 1100, side = 11;
  if (reserve) system.reserve(count);
  for (int k = 0; k < count; ++k) {
    pdem::ParticleState p;
    p.position = {0.004 + 0.007 * (k % side), 0.004 + 0.007 * ((k / side) % side), 0.004 + 0.007 * (k / (side * side))};
    p.velocity = {0.01 * std::sin(k), 0.01 * std::cos(k), 0.0};
    system.add_particle(p);
  }
  for (int k = 0; k < 10; ++k) system.step(1e-6);
  return system;
}

TEST(Memory, ReservedSystemStaysWithin400BytesPerGrain) {
  const pdem::System reserved = lattice(true), grown = lattice(false);
  const double per_grain = static_cast<double>(reserved.memory_bytes()) / static_cast<double>(reserved.size());
  EXPECT_LT(per_grain, 400.0);
  EXPECT_GT(per_grain, 26 * 8.0);  // at least the 26 arrays of doubles per grain
  // Grown one grain at a time, the arrays keep up to twice the room.
  EXPECT_GT(grown.memory_bytes(), reserved.memory_bytes());
  const auto a = pdem::testing::grain_states(reserved), b = pdem::testing::grain_states(grown);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position.x, b[i].position.x);
    EXPECT_EQ(a[i].velocity.y, b[i].velocity.y);
  }
}

TEST(Memory, ACopyOfAReservedSystemStepsLikeTheOriginal) {
  pdem::System original = lattice(true);
  original.reserve(4000);  // room to spare, which a copy must not overrun
  pdem::System copy = original;
  for (int k = 0; k < 20; ++k) original.step(1e-6), copy.step(1e-6);
  const auto a = pdem::testing::grain_states(original), b = pdem::testing::grain_states(copy);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position.z, b[i].position.z);
}

TEST(Memory, GrainsBeyondTheReservationStillFit) {
  pdem::System system{pdem::SystemConfig{}};
  system.reserve(2);
  for (int k = 0; k < 5; ++k) {
    pdem::ParticleState p;
    p.position = {0.005 + 0.007 * k, 0.018, 0.01};
    system.add_particle(p);
  }
  system.step(1e-6);
  EXPECT_EQ(system.size(), 5u);
  EXPECT_NEAR(system.particle(4).position.x, 0.033, 1e-9);
}

}  // namespace
