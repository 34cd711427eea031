// The vector force kernels (AVX2, AVX-512) against the scalar kernel: forces,
// torques, every ledger channel and the contact energy, on random dense,
// spinning configurations against moving walls, for every feature instance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pdem/instruction_set.hpp"
#include "random_grains.hpp"

namespace {

using pdem::InstructionSet;

struct Snapshot {
  std::vector<pdem::Vec3<double>> force, torque;
  pdem::WallLoads walls;
  pdem::EnergyLedger ledger;
  std::vector<pdem::ParticleState> grains;
};

// `count` grains packed so densely that the largest overlap slightly, shaken
// for 2000 steps; the forces at the end and the ledger over the run.
Snapshot run(InstructionSet set, const pdem::ContactParameters& law, bool ledger = true, int count = 150) {
  pdem::SystemConfig config;
  config.box = {0.03, 0.03, 0.04};
  config.contact = law;
  config.instruction_set = set;
  config.ledger = ledger;
  pdem::System system(config);
  pdem::testing::add_random_grains(system, count, 0.0025, 6e-4, 0.998, 0.5, 80.0, 17, 0.0, 0.1);
  pdem::testing::shake(system, 2000, 2e-7, 0.002, 40);
  Snapshot s;
  s.ledger = system.ledger();
  s.grains = pdem::testing::grain_states(system);
  s.walls = system.wall_loads();
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system.size()); ++id) {
    s.force.push_back(system.contact_force(id));
    s.torque.push_back(system.contact_torque(id));
  }
  return s;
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
  for (int w = 0; w < pdem::wall_count; ++w)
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

// Two grains touching in mid-air and a third resting on the floor, far from
// them: three contacts (the pair from both sides, and the floor). The scalar
// kernel runs the law once per contact; a vector kernel once for the pair's
// row, where both grains sit in lanes of one register, and once for the floor.
TEST(VectorKernels, ContactLawCountsItsEvaluationsAndContacts) {
  for (const InstructionSet set : {InstructionSet::scalar, InstructionSet::avx2, InstructionSet::avx512}) {
    if (!pdem::instruction_set_supported(set)) continue;
    pdem::SystemConfig config;
    config.box = {0.1, 0.1, 0.1};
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
    const pdem::ContactLawCounts& after = system.contact_law_counts();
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
