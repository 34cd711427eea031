// SPDX-License-Identifier: MIT
// The vector force kernels (AVX2, AVX-512) against the scalar kernel: forces,
// torques, every ledger channel and the contact energy, on random dense,
// spinning configurations against moving walls, for every feature instance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "pdem/instruction_set.hpp"
#include "random_grains.hpp"

namespace {

using pdem::InstructionSet;

struct Snapshot {
  std::vector<pdem::Vec3<double>> force, torque;
  std::vector<pdem::WallLoad> walls;
  pdem::EnergyLedger ledger;
  std::vector<pdem::ParticleState> grains;
  pdem::ContactLawCounts law;
};

// The system's forces and torques at its latest evaluation, its state and its ledger.
Snapshot snapshot(pdem::System& system) {
  Snapshot s;
  s.ledger = system.ledger();
  s.grains = pdem::testing::grain_states(system);
  s.walls.assign(system.wall_loads().begin(), system.wall_loads().end());
  s.law = system.contact_law_counts();
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system.size()); ++id) {
    s.force.push_back(system.contact_force(id));
    s.torque.push_back(system.contact_torque(id));
  }
  return s;
}

// `count` grains packed so densely that the largest overlap slightly, shaken
// for 2000 steps; the forces at the end and the ledger over the run.
Snapshot run(InstructionSet set, const pdem::ContactParameters& law, bool ledger = true, int count = 150) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.03, 0.03, 0.04});
  config.contact = law;
  config.instruction_set = set;
  config.ledger = ledger;
  pdem::System system(config);
  pdem::testing::add_random_grains(system, count, 0.0025, 6e-4, 0.998, 0.5, 80.0, 17, 0.0, 0.1);
  pdem::testing::shake(system, 2000, 2e-7, 0.002, 40);
  return snapshot(system);
}

double norm(const pdem::Vec3<double>& v) { return std::sqrt(dot(v, v)); }

void expect_agree(const Snapshot& scalar, const Snapshot& vector, const char* what) {
  // The vector kernels sum a grain's contacts in another order and fuse
  // multiply-adds: round-off differences (1e-16 relative per operation),
  // amplified by the chaotic dynamics over 2000 steps of dense contacts to
  // about 1e-9 of the typical force; the ledger channels to 1e-9 of the throughput.
  double force_scale = 0, torque_scale = 0;
  for (std::size_t i = 0; i < scalar.force.size(); ++i)
    force_scale = std::max(force_scale, norm(scalar.force[i])), torque_scale = std::max(torque_scale, norm(scalar.torque[i]));
  ASSERT_GT(force_scale, 0.0);
  for (std::size_t i = 0; i < scalar.force.size(); ++i) {
    EXPECT_LT(norm(scalar.force[i] - vector.force[i]), 1e-7 * force_scale) << what << " grain " << i;
    EXPECT_LT(norm(scalar.torque[i] - vector.torque[i]), 1e-7 * torque_scale + 1e-300) << what << " grain " << i;
    EXPECT_LT(norm(scalar.grains[i].position - vector.grains[i].position), 1e-12) << what << " grain " << i;
  }
  for (int w = 0; w < pdem::box_wall_count; ++w)
    EXPECT_LT(norm(scalar.walls[w].force - vector.walls[w].force), 1e-7 * force_scale * 150) << what << " wall " << w;
  const double scale = 1e-9 * scalar.ledger.throughput() + 1e-300;
  EXPECT_NEAR(scalar.ledger.collision_grain, vector.ledger.collision_grain, scale) << what;
  EXPECT_NEAR(scalar.ledger.collision_wall, vector.ledger.collision_wall, scale) << what;
  EXPECT_NEAR(scalar.ledger.friction_grain, vector.ledger.friction_grain, scale) << what;
  EXPECT_NEAR(scalar.ledger.friction_wall, vector.ledger.friction_wall, scale) << what;
  EXPECT_NEAR(scalar.ledger.wall_work, vector.ledger.wall_work, scale) << what;
  EXPECT_NEAR(scalar.ledger.contact_elastic, vector.ledger.contact_elastic, 1e-9 * scalar.ledger.stored() + 1e-300) << what;
}

void check_all_instances(InstructionSet set) {
  if (!pdem::instruction_set_supported(set)) GTEST_SKIP() << pdem::instruction_set_name(set) << " not available here";
  pdem::ContactParameters paper;
  pdem::ContactParameters no_friction = paper;
  no_friction.gamma_t = 0.0;
  pdem::ContactParameters elastic_normal = paper;
  elastic_normal.gamma_n = 0.0;
  pdem::ContactParameters elastic = no_friction;
  elastic.gamma_n = 0.0;
  pdem::ContactParameters contact_point_arm = paper;
  contact_point_arm.torque_arm = pdem::TorqueArm::contact_point;
  contact_point_arm.clamp = false;
  for (const auto& [law, name] : {std::pair{paper, "paper law"}, std::pair{no_friction, "gamma_t = 0"},
                                  std::pair{elastic_normal, "gamma_n = 0"}, std::pair{elastic, "elastic"},
                                  std::pair{contact_point_arm, "contact-point arm, no clamp"}}) {
    expect_agree(run(InstructionSet::scalar, law), run(set, law), name);
  }
  // 150 grains fill the last group of 8 to 6 lanes; 147 leave its second
  // half (AVX2 takes a group as two halves of 4) empty.
  expect_agree(run(InstructionSet::scalar, paper, true, 147), run(set, paper, true, 147), "paper law, 147 grains");
  const Snapshot without = run(set, paper, false), scalar = run(InstructionSet::scalar, paper, false);
  for (std::size_t i = 0; i < scalar.force.size(); ++i)
    EXPECT_LT(norm(scalar.grains[i].position - without.grains[i].position), 1e-12) << "ledger off, grain " << i;
}

TEST(VectorKernels, Avx512AgreesWithScalarKernel) { check_all_instances(InstructionSet::avx512); }
TEST(VectorKernels, Avx2AgreesWithScalarKernel) { check_all_instances(InstructionSet::avx2); }

// Up to `count` grains of radii uniform in [largest / ratio, largest], placed
// one by one where they overlap no other by more than 0.4 % of the smaller
// radius (walls by up to 0.5 % of the radius), most of them touching an
// earlier one; random velocities and spins.
std::vector<pdem::ParticleState> polydisperse_cluster(const pdem::BoxGeometry& box, int count, double largest,
                                                      double ratio, std::mt19937_64& draw) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<pdem::ParticleState> grains;
  for (int tries = 0; static_cast<int>(grains.size()) < count && tries < 20000; ++tries) {
    pdem::ParticleState p;
    p.radius = largest / ratio + (largest - largest / ratio) * uniform(draw);
    p.mass = 7800.0 * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
    const auto coordinate = [&](double length) { return 0.995 * p.radius + uniform(draw) * (length - 1.99 * p.radius); };
    p.position = {coordinate(box.length_x), coordinate(box.length_y), coordinate(box.height)};
    if (!grains.empty() && uniform(draw) < 0.8) {
      // Most grains are placed touching an earlier one, in a random direction.
      const auto& q = grains[static_cast<std::size_t>(uniform(draw) * static_cast<double>(grains.size()))];
      pdem::Vec3<double> direction{gauss(draw), gauss(draw), gauss(draw)};
      direction = (1.0 / std::sqrt(dot(direction, direction))) * direction;
      const double overlap = 0.003 * std::min(p.radius, q.radius) * uniform(draw);
      p.position = q.position + (p.radius + q.radius - overlap) * direction;
      const auto inside = [&](double x, double length) { return x > 0.995 * p.radius && x < length - 0.995 * p.radius; };
      if (!inside(p.position.x, box.length_x) || !inside(p.position.y, box.length_y) ||
          !inside(p.position.z, box.height))
        continue;
    }
    bool overlaps = false;
    for (const auto& q : grains) {
      const auto d = p.position - q.position;
      overlaps = overlaps || p.radius + q.radius - std::sqrt(dot(d, d)) > 0.004 * std::min(p.radius, q.radius);
    }
    if (overlaps) continue;
    p.velocity = {0.3 * gauss(draw), 0.3 * gauss(draw), 0.3 * gauss(draw)};
    p.angular_velocity = {100.0 * gauss(draw), 100.0 * gauss(draw), 100.0 * gauss(draw)};
    grains.push_back(p);
  }
  return grains;
}

// Strongly polydisperse grains (radii over up to a factor 4) dropped at random
// with small overlaps into a small box, a few to 120 of them (part of a group of
// 8, one group, several), spinning, against a moving floor: a few steps of
// every kernel against the scalar one, for each law variant. Over a few steps
// the dynamics hardly amplifies round-off; what remains is the cancellation in
// the overlap R_i + R_j - d of these shallow contacts (a few 1e-3 of R), which
// leaves forces about 1e-12 apart relative to the largest (measured: 1.4e-12
// for the force, 2.5e-12 for the torque; the tolerances are 1e-11).
TEST(VectorKernels, AgreeWithScalarKernelOnPolydisperseConfigurations) {
  if (!pdem::instruction_set_supported(InstructionSet::avx2)) GTEST_SKIP() << "no vector kernel here";
  std::mt19937_64 draw(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int counts[] = {1, 3, 7, 9, 17, 40, 120};
  int with_contacts = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int count = counts[trial % 7];
    const double largest = 0.0008 + 0.0012 * uniform(draw), ratio = 1.0 + 3.0 * uniform(draw);
    pdem::ContactParameters law;
    switch (trial % 5) {
      case 1: law.gamma_t = 0.0; break;
      case 2: law.gamma_n = 0.0; break;
      case 3: law.torque_arm = pdem::TorqueArm::contact_point, law.clamp = false; break;
      case 4: law.mu = 0.0; break;
    }
    pdem::SystemConfig config;
    config.walls = pdem::box_wall_list({0.012, 0.01, 0.015});
    config.contact = law;
    const std::vector<pdem::ParticleState> grains = polydisperse_cluster(pdem::testing::box_of(config), count, largest, ratio, draw);
    const int steps = 1 + trial % 6;
    const double floor_speed = trial % 3 == 0 ? 0.5 : 0.0;
    auto run = [&](InstructionSet set) {
      pdem::SystemConfig c = config;
      c.instruction_set = set;
      pdem::System system(c);
      for (const auto& p : grains) system.add_particle(p);
      for (int k = 1; k <= steps; ++k) system.step(1e-7, -floor_speed * k * 1e-7, -floor_speed);
      return snapshot(system);
    };
    const Snapshot scalar = run(InstructionSet::scalar);
    double force_scale = 0.0, torque_scale = 0.0;
    for (std::size_t i = 0; i < scalar.force.size(); ++i)
      force_scale = std::max(force_scale, norm(scalar.force[i])), torque_scale = std::max(torque_scale, norm(scalar.torque[i]));
    with_contacts += force_scale > 0.0;
    for (const InstructionSet set : {InstructionSet::avx2, InstructionSet::avx512}) {
      if (!pdem::instruction_set_supported(set)) continue;
      const Snapshot vector = run(set);
      const std::string what = std::string(pdem::instruction_set_name(set)) + ", trial " + std::to_string(trial);
      ASSERT_EQ(vector.force.size(), scalar.force.size()) << what;
      for (std::size_t i = 0; i < scalar.force.size(); ++i) {
        EXPECT_LE(norm(scalar.force[i] - vector.force[i]), 1e-11 * force_scale) << what << ", grain " << i;
        EXPECT_LE(norm(scalar.torque[i] - vector.torque[i]), 1e-11 * torque_scale) << what << ", grain " << i;
        EXPECT_LE(norm(scalar.grains[i].position - vector.grains[i].position), 1e-16) << what << ", grain " << i;
      }
      const double scale = 1e-10 * scalar.ledger.throughput();
      EXPECT_NEAR(scalar.ledger.collision_grain, vector.ledger.collision_grain, scale) << what;
      EXPECT_NEAR(scalar.ledger.collision_wall, vector.ledger.collision_wall, scale) << what;
      EXPECT_NEAR(scalar.ledger.friction_grain, vector.ledger.friction_grain, scale) << what;
      EXPECT_NEAR(scalar.ledger.friction_wall, vector.ledger.friction_wall, scale) << what;
      EXPECT_NEAR(scalar.ledger.wall_work, vector.ledger.wall_work, scale) << what;
      for (int w = 0; w < pdem::box_wall_count; ++w)
        EXPECT_LE(norm(scalar.walls[w].force - vector.walls[w].force), 1e-11 * force_scale * 120) << what << ", wall " << w;
      // The same contacts; each vector evaluation serves between one and a register's lanes of them.
      EXPECT_EQ(vector.law.contacts, scalar.law.contacts) << what;
      EXPECT_LE(vector.law.evaluations, vector.law.contacts) << what;
      EXPECT_GE(vector.law.evaluations * pdem::instruction_set_lanes(set), vector.law.contacts) << what;
    }
  }
  // The test means something only where grains touch.
  EXPECT_GE(with_contacts, 20);
}

// Two grains touching in mid-air and a third resting on the floor, far from
// them: three contacts (the pair from both sides, and the floor). The scalar
// kernel runs the law once per contact; a vector kernel once for the pair's
// row, where both grains sit in lanes of one register, and once for the floor.
TEST(VectorKernels, ContactLawCountsItsEvaluationsAndContacts) {
  for (const InstructionSet set : {InstructionSet::scalar, InstructionSet::avx2, InstructionSet::avx512}) {
    if (!pdem::instruction_set_supported(set)) continue;
    pdem::SystemConfig config;
    config.walls = pdem::box_wall_list({0.1, 0.1, 0.1});
    config.gravity = 0.0;
    config.instruction_set = set;
    pdem::System system(config);
    pdem::ParticleState p;  // radius 3 mm
    p.position = {0.05, 0.05, 0.05};
    system.add_particle(p);
    p.position = {0.05, 0.05, 0.05 + 0.00599};
    system.add_particle(p);
    p.position = {0.01, 0.01, 0.00299};
    system.add_particle(p);
    system.step(1e-7);  // the first step also evaluates the forces at the start
    const pdem::ContactLawCounts before = system.contact_law_counts();
    system.step(1e-7);
    const pdem::ContactLawCounts after = system.contact_law_counts();
    EXPECT_EQ(after.contacts - before.contacts, 3) << pdem::instruction_set_name(set);
    EXPECT_EQ(after.evaluations - before.evaluations, set == InstructionSet::scalar ? 3 : 2)
        << pdem::instruction_set_name(set);
  }
}

TEST(VectorKernels, AutomaticPicksTheWidestSupportedSet) {
  const pdem::System system{pdem::SystemConfig{}};
  EXPECT_EQ(system.instruction_set(), pdem::detect_instruction_set());
  EXPECT_NE(system.instruction_set(), InstructionSet::automatic);
}

}  // namespace
