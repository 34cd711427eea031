// SPDX-License-Identifier: MIT
// The Verlet list finds exactly the contacts an all-pairs search finds, on
// dense random configurations, across many rebuilds as the grains move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

#include "pdem/neighbor_list.hpp"
#include "random_grains.hpp"

namespace {

using Key = std::tuple<int, int, int>;  // (grain, other grain or -1, wall)

std::set<Key> listed_contacts(pdem::System& s) {
  std::set<Key> keys;
  for (const auto& c : s.contacts()) keys.insert({c.particle, c.other, c.other < 0 ? static_cast<int>(c.wall) : -1});
  return keys;
}

std::set<Key> brute_force_contacts(const pdem::System& s) {
  std::set<Key> keys;
  const auto n = static_cast<std::int32_t>(s.size());
  const pdem::BoxGeometry box = pdem::testing::box_of(s.config());
  for (std::int32_t i = 0; i < n; ++i) {
    const pdem::ParticleState a = s.particle(i);
    for (std::int32_t j = i + 1; j < n; ++j) {
      const pdem::ParticleState b = s.particle(j);
      const auto d = a.position - b.position;
      if (std::sqrt(dot(d, d)) < a.radius + b.radius) keys.insert({i, j, -1});
    }
    const double zb = a.position.z - s.floor_height();
    // Written out here, independently of the kernel's own helper.
    const double distance[pdem::box_wall_count] = {a.position.x, box.length_x - a.position.x, a.position.y,
                                               box.length_y - a.position.y, zb, box.height - zb};
    for (int w = 0; w < pdem::box_wall_count; ++w)
      if (distance[w] < a.radius) keys.insert({i, -1, w});
  }
  return keys;
}

void check_against_brute_force(double skin_fraction, unsigned seed) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.04, 0.04, 0.05});
  config.skin_fraction = skin_fraction;
  pdem::System system(config);
  // Radii spread by 10 %, packed so densely that the largest grains start
  // slightly overlapped, fast and spinning, over a shaken floor.
  pdem::testing::add_random_grains(system, 150, 0.0025, 6e-4, 0.998, 0.5, 50.0, seed, 0.0, 0.1);
  const double dt = 2e-7, amplitude = 0.002, omega = 2 * std::numbers::pi * 40;
  std::size_t compared = 0, contacts = 0;
  for (int k = 1; k <= 40000; ++k) {
    const double t = k * dt;
    const std::size_t before = system.neighbor_list_builds();
    system.step(dt, amplitude * (std::cos(omega * t) - 1.0), -amplitude * omega * std::sin(omega * t));
    ASSERT_LE(system.neighbor_list_builds() - before, 1u) << "the list was built twice at step " << k;
    if (k % 100 == 0) {
      const auto listed = listed_contacts(system);
      const auto expected = brute_force_contacts(system);
      ASSERT_EQ(listed, expected) << "at step " << k;
      ++compared;
      contacts += expected.size();
    }
  }
  EXPECT_EQ(compared, 400u);
  EXPECT_GT(contacts, 500u);                    // many contacts compared
  EXPECT_GT(system.neighbor_list_builds(), 20u);  // and many rebuilds
}

// The layout the vector kernel reads: each grain's listed neighbours are
// exactly the grains within R_i + R_j + skin; group g's row s holds, in lane
// l, the s-th neighbour of slot 8 g + l, or that slot itself where the grain
// has fewer neighbours (or there is no grain); a group has as many rows as
// its grain with the most neighbours.
// The separation's minimum image along the periodic axes, written here
// independently of the kernel's: the nearest of the images j + m L, m = -1, 0, 1.
pdem::Vec3<double> nearest_image(pdem::Vec3<double> d, const pdem::Periodicity& periods) {
  double* c[3] = {&d.x, &d.y, &d.z};
  for (int k = 0; k < 3; ++k) {
    if (!periods[k].periodic()) continue;
    double best = *c[k];
    for (int m = -1; m <= 1; ++m)
      if (std::fabs(*c[k] + m * periods[k].length) < std::fabs(best)) best = *c[k] + m * periods[k].length;
    *c[k] = best;
  }
  return d;
}

void check_group_layout(const pdem::Periodicity& periods) {
  const pdem::BoxGeometry box{0.04, 0.04, 0.05};
  pdem::ParticleArrays p;
  const std::size_t n = 203;  // not a whole number of groups
  p.resize(n);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double lengths[3] = {box.length_x, box.length_y, box.height};
  for (std::size_t i = 0; i < n; ++i) {
    p.radius[i] = 0.0025 * (0.9 + 0.2 * u(rng));
    double* r[3] = {&p.x[i], &p.y[i], &p.z[i]};
    // Along a periodic axis anywhere, some of them outside the period (the build wraps them).
    for (int k = 0; k < 3; ++k)
      *r[k] = periods[k].periodic() ? periods[k].low + periods[k].length * (1.5 * u(rng) - 0.25)
                                    : p.radius[i] + (lengths[k] - 2 * p.radius[i]) * u(rng);
    p.id[i] = static_cast<std::int32_t>(i);
  }
  const double skin = 0.0005;
  pdem::NeighborList list;
  list.build(p, periods, skin);
  const double* r[3] = {p.x.data(), p.y.data(), p.z.data()};
  for (int k = 0; k < 3; ++k)
    for (std::size_t i = 0; periods[k].periodic() && i < n; ++i) {
      EXPECT_GE(r[k][i], periods[k].low) << "axis " << k << " slot " << i << " not wrapped";
      EXPECT_LT(r[k][i], periods[k].low + periods[k].length) << "axis " << k << " slot " << i << " not wrapped";
    }
  const int w = pdem::NeighborList::group_width;
  ASSERT_EQ(list.group_count(), (n + w - 1) / w);
  std::size_t listed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::int32_t> expected, found;
    for (std::size_t j = 0; j < n; ++j) {
      const auto d = nearest_image({p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]}, periods);
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (j != i && dot(d, d) < reach * reach) expected.insert(static_cast<std::int32_t>(j));
    }
    for (std::int32_t s = 0; s < list.neighbor_count(i); ++s) found.insert(list.neighbor(i, s));
    EXPECT_EQ(found, expected) << "slot " << i;
    EXPECT_EQ(static_cast<std::size_t>(list.neighbor_count(i)), found.size()) << "slot " << i << " lists a grain twice";
    listed += found.size();
  }
  EXPECT_EQ(list.pair_count(), listed);
  EXPECT_GT(listed, 2 * n);  // dense enough to matter
  for (std::size_t g = 0; g < list.group_count(); ++g) {
    std::int32_t most = 0;
    for (int lane = 0; lane < w; ++lane) {
      const std::size_t i = g * w + lane;
      const std::int32_t count = i < n ? list.neighbor_count(i) : 0;
      EXPECT_EQ(list.counts()[i], count) << "slot " << i;
      most = std::max(most, count);
      for (std::int32_t s = 0; s < list.group_rows()[g]; ++s) {
        const std::int32_t entry = list.entries()[list.group_offsets()[g] + s * w + lane];
        EXPECT_EQ(entry, s < count ? list.neighbor(i, s) : static_cast<std::int32_t>(i)) << "slot " << i << " row " << s;
      }
    }
    EXPECT_EQ(list.group_rows()[g], most) << "group " << g;
  }
}

TEST(NeighborList, GroupLayoutHoldsEveryPairWithinReach) { check_group_layout(pdem::Periodicity{}); }

// Periodic along x alone, and along all three axes (a period of 0.05 m holds
// eight cells of 6 mm; 0.018 m, along x in the second case, holds the fewest
// the list takes, three): every pair within reach at its nearest image.
TEST(NeighborList, GroupLayoutHoldsThePairsAcrossPeriods) {
  pdem::Periodicity x_only{};
  x_only[0] = {0.0, 0.04};
  check_group_layout(x_only);
  pdem::Periodicity all{};
  all[0] = {-0.003, 0.018}, all[1] = {0.001, 0.04}, all[2] = {0.0, 0.05};
  check_group_layout(all);
}

// A cluster flying as a block (zero gravity, a common velocity of 2 m/s on
// top of random motion of 0.01 m/s rms, some grains touching) keeps its
// list: the criterion takes the cluster's common motion off each grain's
// displacement. Measured from rest, the block would need a rebuild every half
// skin, 32 times over its 8 mm of flight. The contacts still match an
// all-pairs search throughout, and no step builds the list twice.
TEST(NeighborList, ABlockInFlightKeepsItsList) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.06, 0.03, 0.04});
  config.gravity = 0.0;
  pdem::System system(config);
  const double radius = 0.0025, pitch = 2.0 * radius * 1.0005;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0.0, 0.01);
  for (int k = 0; k < 120; ++k) {  // 5 x 4 x 6 grains, 0.5 mm from the low-x wall
    pdem::ParticleState p;
    p.radius = radius;
    p.mass = 6e-4;
    p.position = {0.0005 + radius + pitch * (k % 5), 0.002 + radius + pitch * ((k / 5) % 4),
                  0.001 + radius + pitch * (k / 20)};
    p.velocity = {2.0 + gauss(rng), gauss(rng), gauss(rng)};
    system.add_particle(p);
  }
  const double dt = 2e-7;
  system.step(dt);
  const std::size_t builds = system.neighbor_list_builds();
  std::size_t contacts = 0;
  for (int k = 1; k <= 20000; ++k) {
    const std::size_t before = system.neighbor_list_builds();
    system.step(dt);
    ASSERT_LE(system.neighbor_list_builds() - before, 1u) << "at step " << k;
    if (k % 500 == 0) {
      const auto expected = brute_force_contacts(system);
      ASSERT_EQ(listed_contacts(system), expected) << "at step " << k;
      contacts += expected.size();
    }
  }
  EXPECT_GT(system.particle(0).position.x, 0.0105);  // the block did fly 8 mm
  EXPECT_GT(contacts, 0u);
  // Half a skin (0.25 mm) at 0.04 m/s, a fast grain's random speed, takes 6 ms, longer than the flight.
  EXPECT_LE(system.neighbor_list_builds() - builds, 2u);
}

// A grain that moves more than half the skin in one step (400 m/s for 1 us:
// 0.4 mm against 0.3 mm) outruns any list built before the drift: such a step
// drifts first and builds the list where the forces are evaluated. The run
// matches one whose skin is wide enough for the usual order, while a slow
// pair collides and the fast grain flies over it.
TEST(NeighborList, AGrainFasterThanHalfTheSkinPerStep) {
  struct Run {
    std::vector<pdem::ParticleState> grains;
    std::size_t builds;
  };
  auto run = [](double skin_fraction) {
    pdem::SystemConfig config;
    config.walls = pdem::box_wall_list({1.0, 0.05, 0.05});
    config.gravity = 0.0;
    config.skin_fraction = skin_fraction;
    pdem::System system(config);
    pdem::ParticleState fast, a, b;
    fast.position = {0.01, 0.025, 0.04};
    fast.velocity = {400.0, 0.0, 0.0};
    a.position = {0.5, 0.025, 0.01};
    a.velocity = {0.5, 0.0, 0.0};
    b.position = {0.5062, 0.025, 0.01};
    b.velocity = {-0.5, 0.0, 0.0};
    for (const auto& p : {fast, a, b}) system.add_particle(p);
    for (int k = 0; k < 2000; ++k) system.step(1e-6);
    return Run{pdem::testing::grain_states(system), system.neighbor_list_builds()};
  };
  const Run thin = run(0.1), wide = run(0.5);
  EXPECT_GE(thin.builds, 2000u);  // every step
  EXPECT_LT(wide.builds, 1000u);
  EXPECT_NEAR(thin.grains[0].position.x, 0.81, 1e-9);
  EXPECT_LT(thin.grains[1].velocity.x, 0.0);  // the pair collided and rebounded
  for (std::size_t i = 0; i < thin.grains.size(); ++i) {
    EXPECT_NEAR(thin.grains[i].position.x, wide.grains[i].position.x, 1e-12) << "grain " << i;
    EXPECT_NEAR(thin.grains[i].velocity.x, wide.grains[i].velocity.x, 1e-9) << "grain " << i;
  }
}

TEST(NeighborList, MatchesBruteForceAcrossRebuilds) { check_against_brute_force(0.1, 5); }
TEST(NeighborList, MatchesBruteForceWithAThinSkin) { check_against_brute_force(0.01, 6); }

}  // namespace
