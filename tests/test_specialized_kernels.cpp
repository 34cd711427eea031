// SPDX-License-Identifier: MIT
// Each specialised kernel instance agrees with the general kernel (every term
// computed): the same trajectory and the same ledger, on a dense, shaken,
// spinning configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "random_grains.hpp"

namespace {

struct ShakenRun {
  std::vector<pdem::ParticleState> grains;
  pdem::EnergyLedger ledger;
};

ShakenRun shaken(pdem::ContactParameters law, bool specialize, bool ledger) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.03, 0.03, 0.04});
  config.contact = law;
  config.specialize = specialize;
  config.ledger = ledger;
  pdem::System system(config);
  pdem::testing::add_random_grains(system, 120, 0.0025, 6e-4, 1.0, 0.5, 80.0, 21, 0.0, 0.1);
  pdem::testing::shake(system, 5000, 2e-7, 0.002, 40);
  return ShakenRun{pdem::testing::grain_states(system), system.ledger()};
}

void expect_same_trajectory(const ShakenRun& a, const ShakenRun& b) {
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    const auto dx = a.grains[i].position - b.grains[i].position;
    const auto dv = a.grains[i].velocity - b.grains[i].velocity;
    const auto dw = a.grains[i].angular_velocity - b.grains[i].angular_velocity;
    // The instances drop terms that are exactly zero, so the arithmetic is
    // the same up to adding zeros: agreement to round-off.
    EXPECT_LT(std::sqrt(dot(dx, dx)), 1e-15) << "grain " << i;
    EXPECT_LT(std::sqrt(dot(dv, dv)), 1e-12) << "grain " << i;
    EXPECT_LT(std::sqrt(dot(dw, dw)), 1e-9) << "grain " << i;
  }
}

void expect_same_ledger(const pdem::EnergyLedger& a, const pdem::EnergyLedger& b) {
  const double scale = 1e-12 * (a.throughput() + a.stored());
  EXPECT_NEAR(a.collision_grain, b.collision_grain, scale);
  EXPECT_NEAR(a.collision_wall, b.collision_wall, scale);
  EXPECT_NEAR(a.friction_grain, b.friction_grain, scale);
  EXPECT_NEAR(a.friction_wall, b.friction_wall, scale);
  EXPECT_NEAR(a.wall_work, b.wall_work, scale);
  EXPECT_NEAR(a.residual(), b.residual(), scale);
}

TEST(SpecialisedKernels, NoTangentialForceInstanceMatchesGeneralKernel) {
  pdem::ContactParameters law;
  law.gamma_t = 0.0;
  const ShakenRun general = shaken(law, false, true), special = shaken(law, true, true);
  expect_same_trajectory(general, special);
  expect_same_ledger(general.ledger, special.ledger);
  EXPECT_EQ(special.ledger.friction_grain, 0.0);
  EXPECT_GT(special.ledger.collision_grain, 0.0);
}

TEST(SpecialisedKernels, FrictionlessInstanceMatchesGeneralKernel) {
  pdem::ContactParameters law;
  law.mu = 0.0;
  const ShakenRun general = shaken(law, false, true), special = shaken(law, true, true);
  expect_same_trajectory(general, special);
  expect_same_ledger(general.ledger, special.ledger);
}

TEST(SpecialisedKernels, NoNormalDampingInstanceMatchesGeneralKernel) {
  pdem::ContactParameters law;
  law.gamma_n = 0.0;
  const ShakenRun general = shaken(law, false, true), special = shaken(law, true, true);
  expect_same_trajectory(general, special);
  expect_same_ledger(general.ledger, special.ledger);
  EXPECT_EQ(special.ledger.collision_grain, 0.0);
  EXPECT_GT(special.ledger.friction_grain, 0.0);
}

TEST(SpecialisedKernels, LedgerOffLeavesTheTrajectoryUnchanged) {
  const pdem::ContactParameters law;
  const ShakenRun with = shaken(law, true, true), without = shaken(law, true, false);
  expect_same_trajectory(with, without);
  EXPECT_EQ(without.ledger.collision_grain, 0.0);  // nothing booked
  EXPECT_GT(with.ledger.collision_grain, 0.0);
}

}  // namespace
