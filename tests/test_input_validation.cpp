// SPDX-License-Identifier: MIT
// Bad input is refused with a pdem::Error naming the problem; instabilities
// are reported with the step; the library never aborts the host.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "pdem/error.hpp"
#include "pdem/system.hpp"

namespace {

using pdem::ErrorKind;
using pdem::ParticleState;
using pdem::System;
using pdem::SystemConfig;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Runs f, expects a pdem::Error of the given kind whose message contains `words`.
template <class F>
void expect_refused(F&& f, ErrorKind kind, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning '" << words << "'";
  } catch (const pdem::Error& e) {
    EXPECT_EQ(e.kind(), kind);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << "message: " << e.what();
  }
}

ParticleState grain_at(double x, double y, double z) {
  ParticleState p;
  p.position = {x, y, z};
  return p;
}

TEST(InputValidation, RefusesNonPositiveOrNonFiniteMassAndRadius) {
  System s{SystemConfig{}};
  for (const double bad : {0.0, -1e-3, nan, std::numeric_limits<double>::infinity()}) {
    ParticleState p = grain_at(0.01, 0.01, 0.01);
    p.mass = bad;
    expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument, "particle mass");
    p = grain_at(0.01, 0.01, 0.01);
    p.radius = bad;
    expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument, "particle radius");
  }
  EXPECT_EQ(s.size(), 0u);  // nothing was added
}

// A quantity with no bound but finiteness is said to be so, not to lie in "[-inf, inf)".
TEST(InputValidation, NamesAnUnboundedQuantityAsFinite) {
  SystemConfig c;
  c.gravity = nan;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "gravity must be a finite number (got nan)");
}

TEST(InputValidation, RefusesNonFiniteStateAndGrainsOutsideTheBox) {
  System s{SystemConfig{}};
  ParticleState p = grain_at(nan, 0.01, 0.01);
  expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument, "particle position.x");
  p = grain_at(0.01, 0.01, 0.01);
  p.velocity.z = std::numeric_limits<double>::infinity();
  expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument, "particle velocity.z");
  p = grain_at(0.01, 0.01, 0.01);
  p.angular_velocity.y = nan;
  expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument, "particle angular_velocity.y");
  expect_refused([&] { s.add_particle(grain_at(0.05, 0.01, 0.01)); }, ErrorKind::invalid_argument,
                 "must be in front of every wall: it is 0.01325 m behind wall 1 (x_high; inward normal (-1, 0, 0))");
  expect_refused([&] { s.add_particle(grain_at(0.01, 0.01, 0.2)); }, ErrorKind::invalid_argument,
                 "behind wall 5 (ceiling; inward normal (0, 0, -1))");
  p = grain_at(0.01, 0.01, 0.01);
  p.radius = 0.02;  // larger than half the box side
  expect_refused([&] { s.add_particle(p); }, ErrorKind::invalid_argument,
                 "overlaps wall 0 (x_low; inward normal (1, 0, 0)) by 0.5 of its radius (limit max_overlap_fraction = 0.1)");
  EXPECT_EQ(s.size(), 0u);
}

TEST(InputValidation, RefusesOutOfRangeConfiguration) {
  SystemConfig c;
  c.contact.kn = 0.0;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "contact.kn");
  c = SystemConfig{};
  c.contact.gamma_n = -1.0;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "contact.gamma_n");
  c = SystemConfig{};
  c.contact.mu = nan;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "contact.mu");
  c = SystemConfig{};
  c.walls[4].normal = {0.0, 0.0, 0.0};
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "wall 4 normal must be a non-zero vector");
  c = SystemConfig{};
  c.walls[2].velocity.y = nan;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "wall 2 velocity.y");
  c = SystemConfig{};
  c.walls.resize(pdem::max_walls + 1);
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "walls: at most 16 (got 17)");
  c = SystemConfig{};
  c.periodic[0].length = 0.03675;  // the box's x walls cut across it
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "wall 0 must be parallel to the periodic axis x");
  c = SystemConfig{};
  c.walls.clear();
  c.periodic[2].length = 0.1;  // with gravity along -z
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "periodic along z needs gravity = 0");
  c.gravity = 0.0;
  c.periodic[2].length = -1.0;
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "periodic[z].length must be finite and in [0, inf)");
}

TEST(InputValidation, RefusesTimeStepsBeyondTheContactTime) {
  System s{SystemConfig{}};
  s.add_particle(grain_at(0.01, 0.01, 0.01));
  const double limit = s.max_time_step();
  // The lightest pair (m/2) at 10 m/s: 3.2181 (m/2/k_n)^0.4 10^-0.2 = 13.4 us.
  EXPECT_NEAR(limit, 13.4e-6, 0.1e-6);
  expect_refused([&] { s.step(1.01 * limit); }, ErrorKind::invalid_argument, "time step dt");
  expect_refused([&] { s.step(0.0); }, ErrorKind::invalid_argument, "time step dt");
  expect_refused([&] { s.step(nan); }, ErrorKind::invalid_argument, "time step dt");
  EXPECT_EQ(s.steps(), 0);
  s.step(0.5 * limit);
  EXPECT_EQ(s.steps(), 1);
}

TEST(InputValidation, ReportsAGrainLeavingTheBoxWithStepAndId) {
  SystemConfig c;
  c.gravity = 0.0;
  System s(c);
  s.add_particle(grain_at(0.01, 0.01, 0.01));
  ParticleState fast = grain_at(0.02, 0.02, 0.05);
  fast.velocity = {0.0, 0.0, 1e5};  // leaves through the ceiling within a step
  s.add_particle(fast);
  expect_refused([&] { for (int k = 0; k < 10; ++k) s.step(1e-6); }, ErrorKind::unstable, "grain 1 is behind a wall");
  // A failed system refuses further steps instead of carrying on.
  expect_refused([&] { s.step(1e-6); }, ErrorKind::unstable, "failed earlier");
}

TEST(InputValidation, ReportsADeepOverlap) {
  SystemConfig c;
  c.gravity = 0.0;
  System s(c);
  ParticleState a = grain_at(0.01, 0.018, 0.03), b = grain_at(0.0162, 0.018, 0.03);
  a.velocity.x = 150.0;  // far beyond the max_impact_speed the step was sized for
  b.velocity.x = -150.0;
  s.add_particle(a);
  s.add_particle(b);
  expect_refused([&] { for (int k = 0; k < 200; ++k) s.step(1e-6); }, ErrorKind::unstable, "with grain");
}

TEST(InputValidation, ReportsADeepOverlapWithAWall) {
  SystemConfig c;
  c.gravity = 0.0;
  System s(c);
  ParticleState a = grain_at(0.018, 0.018, 0.0035);
  a.velocity.z = -150.0;  // into the floor, far beyond max_impact_speed
  s.add_particle(a);
  expect_refused([&] { for (int k = 0; k < 200; ++k) s.step(1e-6); }, ErrorKind::unstable,
                 "overlap of grain 0 with wall 4 (floor; inward normal (0, 0, 1))");
}

TEST(InputValidation, RefusesOutOfRangeEnumerations) {
  SystemConfig c;
  c.contact.torque_arm = static_cast<pdem::TorqueArm>(7);  // as a host casting an integer might
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "contact.torque_arm");
  c = SystemConfig{};
  c.instruction_set = static_cast<pdem::InstructionSet>(-3);
  expect_refused([&] { System s(c); }, ErrorKind::invalid_argument, "instruction_set");
}

TEST(InputValidation, ReportsAReserveBeyondMemoryAsAPdemError) {
  System s{SystemConfig{}};
  // std::length_error from std::vector before; now refused, and the System still usable.
  expect_refused([&] { s.reserve(std::numeric_limits<std::size_t>::max()); }, ErrorKind::invalid_argument,
                 "at most 2^31 - 1");
  s.add_particle(grain_at(0.01, 0.01, 0.01));
  s.step(1e-6);
  EXPECT_EQ(s.size(), 1u);
}

// Many grains at one point filled the memory with their pairs (20000 grains:
// 2.6 GB and 24 s) before the overlap guard named them: the list's build
// refuses a cell fuller than non-overlapping grains can be, at once, and the
// host can still move them apart.
TEST(InputValidation, RefusesGrainsPiledAtOnePointBeforeListingTheirPairs) {
  System s{SystemConfig{}};
  std::vector<pdem::ParticleState> pile(20000, grain_at(0.018, 0.018, 0.02));
  for (auto& g : pile) g.radius = 0.001;
  s.add_particles(pile);
  expect_refused([&] { s.step(1e-7); }, ErrorKind::invalid_argument, "20000 grains in one cell");
  EXPECT_EQ(s.steps(), 0);
  EXPECT_LT(s.memory_bytes(), std::size_t{64} << 20);
  // Three at one point: refused by the same test, then moved apart, they step.
  System three{SystemConfig{}};
  for (int k = 0; k < 3; ++k) three.add_particle(grain_at(0.018, 0.018, 0.02));
  expect_refused([&] { three.step(1e-6); }, ErrorKind::invalid_argument, "3 grains in one cell");
  three.set_particle(1, grain_at(0.018, 0.018, 0.03));
  three.set_particle(2, grain_at(0.018, 0.018, 0.04));
  three.step(1e-6);
  EXPECT_EQ(three.steps(), 1);
}

TEST(InputValidation, ReportsCoincidentGrainsAsAnOverlapNotAsOutsideTheBox) {
  System s{SystemConfig{}};
  s.add_particle(grain_at(0.018, 0.018, 0.02));
  s.add_particle(grain_at(0.018, 0.018, 0.02));
  // Their normal was 0/0: NaN forces, reported as a grain "behind a wall (or not finite)".
  expect_refused([&] { s.step(1e-6); }, ErrorKind::invalid_argument, "is 2 of the radius");
  // The placement is refused as long as it stands, naming the cause; nothing was stepped.
  expect_refused([&] { s.step(1e-6); }, ErrorKind::invalid_argument, "at the same position");
  EXPECT_EQ(s.steps(), 0);
  // Moved apart, the grains step on.
  s.set_particle(1, grain_at(0.018, 0.018, 0.03));
  s.step(1e-6);
  EXPECT_EQ(s.steps(), 1);
}

TEST(InputValidation, KeepsTheCellsOfAHugeBoxOfTheOrderOfItsGrains) {
  // 1e6 m across with 6 mm cells would be 1.6e8 cells along x alone: the
  // cell count overflowed an int (a read past the cells) or std::bad_alloc.
  SystemConfig c;
  c.walls = pdem::box_wall_list({1e6, 1e6, 1e6});
  c.gravity = 0.0;
  System s(c);
  s.add_particle(grain_at(10.0, 10.0, 10.0));
  s.add_particle(grain_at(5e5, 5e5, 5e5));
  s.add_particle(grain_at(5e5, 5e5, 5e5 + 0.0059));  // touching the second
  EXPECT_EQ(s.contacts().size(), 1u);  // the touching pair, found through the coarse cells
  for (int k = 0; k < 10; ++k) s.step(1e-6);
  EXPECT_LT(s.memory_bytes(), 4u << 20) << s.memory_bytes() << " bytes";
}

}  // namespace
