// SPDX-License-Identifier: MIT
// An elastic (gamma = 0) gas of 300 grains in a closed box, 1e5 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>

#include "collision.hpp"
#include "pdem/hertz.hpp"
#include "random_grains.hpp"

namespace {

TEST(ElasticGas, TotalEnergyDriftBoundedOver1e5Steps) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.06, 0.06, 0.06});  // volume fraction 0.16
  config.gravity = 0.0;
  config.contact.gamma_n = 0.0;
  config.contact.gamma_t = 0.0;
  pdem::System gas(config);
  const double radius = 0.003, mass = 9.08e-4, speed = 0.6;  // rms speed about 1 m/s
  pdem::testing::add_random_grains(gas, 300, radius, mass, 1.05, speed, 0.0, 11);
  // dt = t_c / 50 at a typical relative impact speed of 1.5 m/s.
  const double dt = pdem::hertz_contact_time(0.5 * mass, config.contact.kn, 1.5) / 50.0;
  const double e0 = gas.ledger().stored();
  int collisions = 0;
  std::size_t previous_contacts = 0;
  double worst = 0.0;
  std::size_t most_in_progress = 0;
  for (int k = 0; k < 100000; ++k) {
    gas.step(dt);
    if (k % 10 == 0) {  // contacts last ~50 steps: sampling every 10 sees each start
      const std::size_t now = gas.contacts().size();
      if (now > previous_contacts) collisions += static_cast<int>(now - previous_contacts);
      previous_contacts = now;
      most_in_progress = std::max(most_in_progress, now);
      worst = std::max(worst, std::fabs(gas.ledger().stored() - e0));
    }
  }
  ASSERT_GT(collisions, 300);  // a real gas: each grain collided about twice or more

  // The bound. Velocity Verlet has no secular energy error for a smooth
  // conservative force, but a Hertz contact is not smooth at a = 0: each
  // collision leaves an energy error, which the head-on two-body collision at
  // the same dt/t_c measures (eps, relative to the energy of the collision).
  // N collisions with at most twice the mean pair energy each, errors of one
  // sign at worst, oblique and wall impacts allowed a factor 10 more, and a
  // collision in progress holds at most ~eps_mid = (pi dt / t_c)^2 of its energy:
  //   |E(t) - E(0)| <= 10 N eps 2 E0/300 + (most contacts in progress) eps_mid 2 E0/300.
  pdem::damper::Scene scene;
  scene.contact.gamma_n = scene.contact.gamma_t = 0.0;
  scene.run.dt = dt;
  pdem::damper::CollisionSetup setup;
  setup.normal_speed = 1.5;
  const auto single = pdem::damper::run_collision(scene, setup);
  const double eps = std::fabs(single.e_n * single.e_n - 1.0);
  const double eps_mid = std::pow(std::numbers::pi / 50.0, 2);
  const double pair_energy = 2.0 * e0 / 300.0;
  const double bound = 10.0 * collisions * eps * pair_energy + most_in_progress * eps_mid * pair_energy;
  std::printf("elastic gas: %d collisions, |dE|max/E0 = %.3g, bound/E0 = %.3g (eps = %.3g)\n", collisions,
              worst / e0, bound / e0, eps);
  EXPECT_LT(worst, bound) << "collisions " << collisions << " eps " << eps << " bound/E0 " << bound / e0;
  // And, in absolute terms, the gas keeps its energy to 1e-4.
  EXPECT_LT(worst / e0, 1e-4);
}

}  // namespace
