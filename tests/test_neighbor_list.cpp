// The Verlet list finds exactly the contacts an all-pairs search finds, on
// dense random configurations, across many rebuilds as the grains move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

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
  const pdem::BoxGeometry& box = s.config().box;
  for (std::int32_t i = 0; i < n; ++i) {
    const pdem::ParticleState a = s.particle(i);
    for (std::int32_t j = i + 1; j < n; ++j) {
      const pdem::ParticleState b = s.particle(j);
      const auto d = a.position - b.position;
      if (std::sqrt(dot(d, d)) < a.radius + b.radius) keys.insert({i, j, -1});
    }
    const double zb = a.position.z - s.floor_height();
    // Written out here, independently of the kernel's own helper.
    const double distance[pdem::wall_count] = {a.position.x, box.length_x - a.position.x, a.position.y,
                                               box.length_y - a.position.y, zb, box.height - zb};
    for (int w = 0; w < pdem::wall_count; ++w)
      if (distance[w] < a.radius) keys.insert({i, -1, w});
  }
  return keys;
}

void check_against_brute_force(double skin_fraction, unsigned seed) {
  pdem::SystemConfig config;
  config.box = {0.04, 0.04, 0.05};
  config.skin_fraction = skin_fraction;
  pdem::System system(config);
  // Radii spread by 10 %, packed so densely that the largest grains start
  // slightly overlapped, fast and spinning, over a shaken floor.
  pdem::testing::add_random_grains(system, 150, 0.0025, 6e-4, 0.998, 0.5, 50.0, seed, 0.0, 0.1);
  const double dt = 2e-7, amplitude = 0.002, omega = 2 * std::numbers::pi * 40;
  std::size_t compared = 0, contacts = 0;
  for (int k = 1; k <= 40000; ++k) {
    const double t = k * dt;
    system.step(dt, amplitude * (std::cos(omega * t) - 1.0), -amplitude * omega * std::sin(omega * t));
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

TEST(NeighborList, MatchesBruteForceAcrossRebuilds) { check_against_brute_force(0.1, 5); }
TEST(NeighborList, MatchesBruteForceWithAThinSkin) { check_against_brute_force(0.01, 6); }

}  // namespace
