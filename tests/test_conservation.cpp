// SPDX-License-Identifier: MIT
// Momentum and angular momentum in grain-grain collisions (no walls, no gravity).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "random_grains.hpp"

namespace {

using pdem::ParticleState;
using pdem::System;
using pdem::SystemConfig;
using pdem::Vec3;

struct Momenta {
  Vec3<double> linear{0, 0, 0}, angular{0, 0, 0};
  double linear_scale = 0, angular_scale = 0;  // sums of magnitudes: the round-off scale
};

Momenta momenta(const System& s) {
  Momenta m;
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(s.size()); ++id) {
    const ParticleState p = s.particle(id);
    const Vec3<double> momentum = p.mass * p.velocity;
    const Vec3<double> orbital = cross(p.position, momentum);
    m.linear = m.linear + momentum;
    m.angular = m.angular + orbital + p.inertia * p.angular_velocity;
    m.linear_scale += std::sqrt(dot(momentum, momentum));
    m.angular_scale += std::sqrt(dot(orbital, orbital)) + p.inertia * std::sqrt(dot(p.angular_velocity, p.angular_velocity));
  }
  return m;
}

double norm(const Vec3<double>& v) { return std::sqrt(dot(v, v)); }

// A dense, spinning cluster in the middle of a large box: many frictional
// collisions, and no grain reaches a wall within the run.
System colliding_cluster(pdem::TorqueArm arm, pdem::InstructionSet set) {
  SystemConfig config;
  config.walls = pdem::box_wall_list({0.3, 0.3, 0.3});
  config.gravity = 0.0;
  config.contact.torque_arm = arm;
  config.instruction_set = set;
  System system(config);
  SystemConfig cluster = config;
  cluster.walls = pdem::box_wall_list({0.03, 0.03, 0.03});
  System layout(cluster);
  pdem::testing::add_random_grains(layout, 64, 0.003, 9.08e-4, 1.05, 0.5, 200.0, 7);
  for (std::int32_t id = 0; id < 64; ++id) {
    ParticleState p = layout.particle(id);
    p.position = p.position + Vec3<double>{0.135, 0.135, 0.135};
    system.add_particle(p);
  }
  return system;
}

int run_and_count_contacts(System& system, int steps) {
  const double dt = 2e-7;
  int contact_samples = 0;
  for (int k = 0; k < steps; ++k) {
    system.step(dt);
    if (k % 100 == 0) contact_samples += static_cast<int>(system.contacts().size());
  }
  return contact_samples;
}

// The scalar reference kernel and the widest vector kernel of this processor.
class Conservation : public ::testing::TestWithParam<pdem::InstructionSet> {
 protected:
  void SetUp() override {
    if (GetParam() != pdem::InstructionSet::scalar && pdem::detect_instruction_set() == pdem::InstructionSet::scalar)
      GTEST_SKIP() << "no vector kernel on this processor";
  }
};

TEST_P(Conservation, LinearAndAngularMomentumToRoundOffWithContactPointArm) {
  System system = colliding_cluster(pdem::TorqueArm::contact_point, GetParam());
  const Momenta before = momenta(system);
  const int contacts = run_and_count_contacts(system, 20000);
  const Momenta after = momenta(system);
  ASSERT_GT(contacts, 50);  // the grains did collide
  // Forces and torques of a pair are exact negatives (bitwise), so only the
  // round-off of the sums remains: ~1e-16 per operation, ~1e4 steps.
  EXPECT_LT(norm(after.linear - before.linear), 1e-12 * before.linear_scale);
  EXPECT_LT(norm(after.angular - before.angular), 1e-12 * before.angular_scale);
}

TEST_P(Conservation, RadiusArmConservesLinearMomentumAndAngularMomentumToOverlapOrder) {
  // With the paper's arm R_i, the pair torques miss the centre distance by
  // the overlap a: angular momentum changes by about a/d of the frictional
  // angular impulse (a/d ~ 1e-3), linear momentum is still exact.
  System system = colliding_cluster(pdem::TorqueArm::radius, GetParam());
  const Momenta before = momenta(system);
  run_and_count_contacts(system, 20000);
  const Momenta after = momenta(system);
  EXPECT_LT(norm(after.linear - before.linear), 1e-12 * before.linear_scale);
  const double change = norm(after.angular - before.angular);
  EXPECT_GT(change, 1e-10 * before.angular_scale);
  EXPECT_LT(change, 1e-3 * before.angular_scale);
}

INSTANTIATE_TEST_SUITE_P(Kernels, Conservation,
                         ::testing::Values(pdem::InstructionSet::scalar, pdem::InstructionSet::automatic),
                         [](const auto& info) {
                           return std::string(info.param == pdem::InstructionSet::scalar ? "scalar" : "vector");
                         });

}  // namespace
