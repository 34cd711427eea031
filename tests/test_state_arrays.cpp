// SPDX-License-Identifier: MIT
// The whole-array state and results in id order (System::get_positions and
// the rest, and their Eigen forms), the contacts' forces and dissipation
// rates, and a host that integrates the grains itself with pdem's forces.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "pdem/eigen.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/system.hpp"
#include "random_grains.hpp"

namespace {

using pdem::InstructionSet;
using pdem::Vec3;

double norm(const Vec3<double>& v) { return std::sqrt(dot(v, v)); }
Vec3<double> row(const std::vector<double>& a, std::size_t k) { return {a[3 * k], a[3 * k + 1], a[3 * k + 2]}; }

pdem::SystemConfig dense_box(InstructionSet set) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.03, 0.03, 0.04});
  config.instruction_set = set;
  return config;
}

// 150 grains of nearly one size packed so densely that most neighbours
// overlap, shaken for 500 steps: contacts with grains and walls, and slots
// reordered by the list's builds.
void fill_and_shake(pdem::System& system) {
  pdem::testing::add_random_grains(system, 150, 0.0025, 6e-4, 0.998, 0.5, 80.0, 17, 0.0, 0.002);
  pdem::testing::shake(system, 500, 2e-7, 0.002, 40);
}

std::vector<double> positions_of(pdem::System& s) {
  std::vector<double> a(3 * s.size());
  s.get_positions(a);
  return a;
}
std::vector<double> forces_of(pdem::System& s) {
  std::vector<double> a(3 * s.size());
  s.get_forces(a);
  return a;
}

class StateArrays : public ::testing::TestWithParam<InstructionSet> {
 protected:
  void SetUp() override {
    if (GetParam() != InstructionSet::scalar && !pdem::instruction_set_supported(GetParam()))
      GTEST_SKIP() << "this processor lacks " << pdem::instruction_set_name(GetParam());
  }
};

TEST_P(StateArrays, GetReturnsEachGrainInIdOrder) {
  pdem::System system(dense_box(GetParam()));
  fill_and_shake(system);
  ASSERT_GT(system.neighbor_list_builds(), 0u);
  const std::size_t n = system.size();
  std::vector<double> x(3 * n), v(3 * n), w(3 * n), f(3 * n), t(3 * n), r(n), m(n), inertia(n);
  system.get_positions(x), system.get_velocities(v), system.get_angular_velocities(w);
  system.get_forces(f), system.get_torques(t);
  system.get_radii(r), system.get_masses(m), system.get_inertias(inertia);
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(n); ++id) {
    const pdem::ParticleState p = system.particle(id);
    const std::size_t k = static_cast<std::size_t>(id);
    EXPECT_EQ(norm(row(x, k) - p.position), 0.0) << id;
    EXPECT_EQ(norm(row(v, k) - p.velocity), 0.0) << id;
    EXPECT_EQ(norm(row(w, k) - p.angular_velocity), 0.0) << id;
    EXPECT_EQ(norm(row(f, k) - system.contact_force(id)), 0.0) << id;
    EXPECT_EQ(norm(row(t, k) - system.contact_torque(id)), 0.0) << id;
    EXPECT_EQ(r[k], p.radius);
    EXPECT_EQ(m[k], p.mass);
    EXPECT_EQ(inertia[k], p.inertia);
  }
}

// pdem/eigen.hpp: the same arrays as Eigen matrices, contiguous or not.
TEST(EigenArrays, ReadAndWriteRowsInIdOrder) {
  pdem::System system(dense_box(InstructionSet::automatic));
  fill_and_shake(system);
  const std::size_t n = system.size();
  const pdem::Rows3 x = pdem::positions(system);
  EXPECT_EQ(std::vector<double>(x.data(), x.data() + x.size()), positions_of(system));
  // Velocities from columns 2..4 of a wider matrix (rows not contiguous), and back into another such block.
  Eigen::MatrixXd wide = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 6);
  wide.middleCols(2, 3) = 0.5 * pdem::velocities(system);
  pdem::set_velocities(system, wide.middleCols(2, 3));
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> out =
      Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>::Zero(static_cast<Eigen::Index>(n), 6);
  pdem::get_velocities(system, out.middleCols(1, 3));
  EXPECT_EQ(out.middleCols(1, 3), wide.middleCols(2, 3));
  EXPECT_EQ(system.particle(7).velocity.y, wide(7, 3));
  EXPECT_EQ(pdem::radii(system)(3), system.particle(3).radius);
  EXPECT_EQ(pdem::masses(system)(3), system.particle(3).mass);
  EXPECT_EQ(pdem::forces(system)(5, 2), system.contact_force(5).z);
  pdem::Rows3 short_rows(static_cast<Eigen::Index>(n - 1), 3);
  EXPECT_THROW(pdem::get_positions(system, short_rows), pdem::Error);
}

// Forces at positions set in bulk equal those of a System built from
// scratch at the same state: with the list kept (small moves) and rebuilt.
TEST_P(StateArrays, SetPositionsKeepsTheListWithinTheSkinAndGivesTheForcesOfThatState) {
  pdem::System system(dense_box(GetParam()));
  fill_and_shake(system);
  system.evaluate_forces();
  const double half_skin = 0.5 * system.config().skin_fraction * 2.0 * 0.0025;
  for (const bool rebuild : {false, true}) {
    const std::size_t builds = system.neighbor_list_builds();
    std::vector<double> x = positions_of(system);
    if (!rebuild) {  // each grain by 2 % of the half skin, alternately forwards and back along an axis
      for (std::size_t k = 0; k < system.size(); ++k) x[3 * k + k % 3] += (k % 2 ? 1.0 : -1.0) * 0.02 * half_skin;
    } else {  // the upper grains lifted by 2.5 half skins: 1.25 from the common translation
      for (std::size_t k = 0; k < system.size(); ++k)
        if (x[3 * k + 2] > 0.012) x[3 * k + 2] += 2.5 * half_skin;
    }
    system.set_positions(x);
    const std::vector<double> f = forces_of(system);
    EXPECT_EQ(system.neighbor_list_builds(), builds + (rebuild ? 1u : 0u));

    pdem::SystemConfig config = dense_box(GetParam());
    pdem::System fresh(config);
    fresh.set_wall_frame(system.wall_frame());
    for (pdem::ParticleState p : pdem::testing::grain_states(system)) fresh.add_particle(p);
    const std::vector<double> expected = forces_of(fresh);
    double scale = 0.0;
    for (std::size_t k = 0; k < system.size(); ++k) scale = std::max(scale, norm(row(expected, k)));
    ASSERT_GT(scale, 0.0);
    // The same contacts, summed in another order: round-off.
    for (std::size_t k = 0; k < system.size(); ++k)
      EXPECT_LT(norm(row(f, k) - row(expected, k)), 1e-12 * scale) << "grain " << k << ", rebuild " << rebuild;
  }
}

TEST_P(StateArrays, ARefusedSetChangesNothing) {
  pdem::System system(dense_box(GetParam()));
  fill_and_shake(system);
  const std::vector<double> before = positions_of(system), f_before = forces_of(system);
  auto scalars = [&] {  // radii, masses, inertias
    std::vector<double> r(system.size()), m(system.size()), i(system.size());
    system.get_radii(r), system.get_masses(m), system.get_inertias(i);
    r.insert(r.end(), m.begin(), m.end());
    r.insert(r.end(), i.begin(), i.end());
    return r;
  };
  auto vectors = [&] {  // velocities, spins
    std::vector<double> v(3 * system.size()), w(3 * system.size());
    system.get_velocities(v), system.get_angular_velocities(w);
    v.insert(v.end(), w.begin(), w.end());
    return v;
  };
  const std::vector<double> scalars_before = scalars(), vectors_before = vectors();
  const std::size_t builds = system.neighbor_list_builds();
  std::vector<double> x = before;
  x[3 * 7 + 2] = -0.001;  // grain 7 below the floor
  try {
    system.set_positions(x);
    FAIL() << "accepted a grain behind the floor";
  } catch (const pdem::Error& e) {
    EXPECT_EQ(e.kind(), pdem::ErrorKind::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("set_positions: grain 7:"), std::string::npos) << e.what();
  }
  std::vector<double> short_array(3 * system.size() - 1);
  EXPECT_THROW(system.set_positions(short_array), pdem::Error);
  EXPECT_THROW(system.get_positions(short_array), pdem::Error);
  std::vector<double> masses(system.size(), 1e-3);
  masses[3] = -1.0;
  EXPECT_THROW(system.set_masses(masses), pdem::Error);
  std::vector<double> radii(system.size(), 0.0025);
  radii[5] = std::nan("");
  EXPECT_THROW(system.set_radii(radii), pdem::Error);
  std::vector<double> v(3 * system.size(), 0.1);
  v[3 * 9 + 1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(system.set_velocities(v), pdem::Error);
  EXPECT_THROW(system.set_angular_velocities(v), pdem::Error);
  EXPECT_EQ(positions_of(system), before);
  EXPECT_EQ(forces_of(system), f_before);
  EXPECT_EQ(scalars(), scalars_before);
  EXPECT_EQ(vectors(), vectors_before);
  EXPECT_EQ(system.neighbor_list_builds(), builds);
  system.step(2e-7);  // and it still steps
}

// What the accepted setters change besides the values: radii rebuild the
// list (the skin follows the largest), masses move the time-step limit.
// set_positions checks the positions in one vectorised pass and validates a
// grain fully only to name it: each placement set_particle refuses, it must
// refuse too, and each one set_particle takes, take (at the overlap limit's
// edge both ways, against a tilted wall, and without walls along a period).
TEST(StateArraysEffects, SetPositionsRefusesWhatSetParticleRefuses) {
  for (const bool periodic : {false, true}) {
    pdem::SystemConfig config;
    config.walls = {pdem::WallPlane{{0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, {}, "floor"},
                    pdem::WallPlane{{0.3, 0.0, -1.0}, {0.0, 0.0, 0.05}, {}, "tilted ceiling"}};
    if (periodic) config.walls.resize(1), config.periodic[0] = {0.0, 0.1}, config.periodic[1] = {0.0, 0.1};
    pdem::System system(config);
    for (int k = 0; k < 3; ++k) {
      pdem::ParticleState g;
      g.position = {0.02 + 0.02 * k, 0.05, 0.01};
      g.radius = 0.002;
      system.add_particle(g);
    }
    const double r = 0.002, f = config.max_overlap_fraction;
    const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
    for (const double z : {r * (1 - f) * (1 - 1e-12), r * (1 - f) * (1 + 1e-12), -1e-9, 0.0, nan, inf, -inf, 0.01}) {
      std::vector<double> x = positions_of(system);
      x[3 * 1 + 2] = z;
      pdem::ParticleState moved = system.particle(1);
      moved.position.z = z;
      bool one_refused = false, all_refused = false;
      pdem::System probe = system;
      try {
        probe.set_particle(1, moved);
      } catch (const pdem::Error&) {
        one_refused = true;
      }
      try {
        system.set_positions(x);
      } catch (const pdem::Error& e) {
        all_refused = true;
        EXPECT_NE(std::string(e.what()).find("set_positions: grain 1:"), std::string::npos) << e.what();
      }
      EXPECT_EQ(all_refused, one_refused) << "z = " << z << (periodic ? ", periodic" : "");
    }
  }
}

TEST(StateArraysEffects, RadiiRebuildTheListAndMassesMoveTheTimeStepLimit) {
  pdem::System system(dense_box(InstructionSet::automatic));
  fill_and_shake(system);
  system.evaluate_forces();
  const std::size_t builds = system.neighbor_list_builds();
  std::vector<double> r(system.size());
  system.get_radii(r);
  for (double& x : r) x *= 0.999;
  system.set_radii(r);
  system.evaluate_forces();
  EXPECT_EQ(system.neighbor_list_builds(), builds + 1);
  EXPECT_EQ(system.particle(4).radius, r[4]);
  const double limit = system.max_time_step();
  std::vector<double> m(system.size());
  system.get_masses(m);
  for (double& x : m) x *= 4.0;
  system.set_masses(m);
  // The limit is the Hertz contact time of the lightest pair, which goes as m^(2/5).
  EXPECT_NEAR(system.max_time_step() / limit, std::pow(4.0, 0.4), 1e-12);
  EXPECT_NEAR(system.particle(4).inertia, 0.4 * m[4] * r[4] * r[4], 1e-15 * m[4] * r[4] * r[4]);
  system.step(std::pow(4.0, 0.4) * 2e-7);
}

// Each contact's forces, as contacts() reports them, add up to every grain's
// contact force and torque as the pass computed them: after a step (at the
// predicted velocities) and after an evaluation at a state set by the host.
TEST_P(StateArrays, ContactForcesAddUpToTheGrainsForces) {
  pdem::SystemConfig config = dense_box(GetParam());
  config.contact.torque_arm = pdem::TorqueArm::contact_point;  // arms that differ per contact
  pdem::System system(config);
  fill_and_shake(system);
  for (int evaluation = 0; evaluation < 2; ++evaluation) {
    if (evaluation == 1) {
      std::vector<double> v(3 * system.size());
      system.get_velocities(v);
      for (double& c : v) c *= 0.5;
      system.set_velocities(v);
    }
    const std::size_t n = system.size();
    std::vector<Vec3<double>> force(n, {0.0, 0.0, 0.0}), torque(n, {0.0, 0.0, 0.0});
    const std::vector<pdem::Contact> contacts = system.contacts();
    int with_grains = 0, with_walls = 0, dissipating = 0;
    for (const pdem::Contact& c : contacts) {
      const Vec3<double> on_particle = c.normal_force * c.normal + c.tangential_force;
      force[c.particle] = force[c.particle] + on_particle;
      const double arm_fraction = c.other >= 0 ? 0.5 : 1.0;  // contact_point: R - a/2 (grains), R - a (walls)
      const double arm = system.particle(c.particle).radius - arm_fraction * c.overlap;
      torque[c.particle] = torque[c.particle] - arm * cross(c.normal, c.tangential_force);
      if (c.other >= 0) {
        ++with_grains;
        const double arm_other = system.particle(c.other).radius - 0.5 * c.overlap;
        force[c.other] = force[c.other] - on_particle;
        torque[c.other] = torque[c.other] - arm_other * cross(c.normal, c.tangential_force);
      } else {
        ++with_walls;
      }
      EXPECT_NEAR(norm(c.normal), 1.0, 1e-14);
      EXPECT_GE(c.normal_force, 0.0);  // the clamp
      // Viscous damping below the cap, and Coulomb's cap: never a source.
      EXPECT_GE(c.friction_power, 0.0);
      if (c.collision_power > 0.0) ++dissipating;
    }
    ASSERT_GT(with_grains, 20);
    ASSERT_GT(with_walls, 5);
    EXPECT_GT(dissipating, 0);
    double scale = 0.0, torque_scale = 0.0;
    for (std::int32_t id = 0; id < static_cast<std::int32_t>(n); ++id)
      scale = std::max(scale, norm(system.contact_force(id))),
      torque_scale = std::max(torque_scale, norm(system.contact_torque(id)));
    for (std::int32_t id = 0; id < static_cast<std::int32_t>(n); ++id) {
      EXPECT_LT(norm(force[id] - system.contact_force(id)), 1e-12 * scale) << "grain " << id << ", " << evaluation;
      EXPECT_LT(norm(torque[id] - system.contact_torque(id)), 1e-12 * torque_scale)
          << "grain " << id << ", " << evaluation;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(InstructionSets, StateArrays,
                         ::testing::Values(InstructionSet::scalar, InstructionSet::avx2, InstructionSet::avx512),
                         [](const auto& info) { return std::string(pdem::instruction_set_name(info.param)); });

// The dissipation rates integrated over a collision give the ledger's
// dissipation: two grains meeting head-on with sliding friction, at 200
// steps per contact; the ledger's trapezoid of F . dx and the trapezoid of
// the rates differ by O((dt/t_c)^2) of the collision's dissipation (measured:
// 6e-5 collisional, 3e-5 frictional).
TEST(DissipationRates, IntegrateToTheLedgersAccounts) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.05, 0.05, 0.05});
  config.gravity = 0.0;
  pdem::System system(config);
  pdem::ParticleState a, b;
  a.position = {0.02, 0.025, 0.025}, b.position = {0.0262, 0.0252, 0.025};
  a.velocity = {0.5, 0.1, 0.0}, b.velocity = {-0.5, -0.1, 0.0};
  system.add_particle(a), system.add_particle(b);
  system.reset_ledger();
  const double dt = 1e-7;  // about t_c / 200 at 1 m/s
  auto total = [&] {
    std::vector<pdem::GrainDissipation> rates(system.size());
    system.get_dissipation_rates(rates);
    pdem::GrainDissipation sum;
    for (const auto& r : rates)
      sum.collision_grain += r.collision_grain, sum.friction_grain += r.friction_grain,
          sum.collision_wall += r.collision_wall, sum.friction_wall += r.friction_wall;
    return sum;
  };
  pdem::GrainDissipation before = total(), integral;
  int in_contact = 0;
  for (int k = 0; k < 6000; ++k) {
    system.step(dt);
    const pdem::GrainDissipation now = total();
    integral.collision_grain += 0.5 * dt * (before.collision_grain + now.collision_grain);
    integral.friction_grain += 0.5 * dt * (before.friction_grain + now.friction_grain);
    in_contact += system.contacts().empty() ? 0 : 1;
    before = now;
  }
  const pdem::EnergyLedger ledger = system.ledger();
  ASSERT_GT(in_contact, 100);
  ASSERT_GT(ledger.collision_grain, 0.0);
  ASSERT_GT(ledger.friction_grain, 0.0);
  EXPECT_NEAR(integral.collision_grain, ledger.collision_grain, 3e-4 * ledger.collision_grain);
  EXPECT_NEAR(integral.friction_grain, ledger.friction_grain, 3e-4 * ledger.friction_grain);
}

// The same at a wall: a grain thrown obliquely at the floor, without gravity.
TEST(DissipationRates, IntegrateToTheLedgersWallAccounts) {
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.05, 0.05, 0.05});
  config.gravity = 0.0;
  pdem::System system(config);
  pdem::ParticleState grain;
  grain.position = {0.025, 0.025, 0.0031}, grain.velocity = {0.3, 0.0, -0.5};
  system.add_particle(grain);
  system.reset_ledger();
  const double dt = 1e-7;
  std::vector<pdem::GrainDissipation> rates(1);
  system.get_dissipation_rates(rates);
  pdem::GrainDissipation before = rates[0], integral;
  for (int k = 0; k < 6000; ++k) {
    system.step(dt);
    system.get_dissipation_rates(rates);
    integral.collision_wall += 0.5 * dt * (before.collision_wall + rates[0].collision_wall);
    integral.friction_wall += 0.5 * dt * (before.friction_wall + rates[0].friction_wall);
    integral.collision_grain += rates[0].collision_grain + rates[0].friction_grain;  // none: one grain
    before = rates[0];
  }
  const pdem::EnergyLedger ledger = system.ledger();
  ASSERT_GT(ledger.collision_wall, 0.0);
  ASSERT_GT(ledger.friction_wall, 0.0);
  EXPECT_EQ(integral.collision_grain, 0.0);
  EXPECT_NEAR(integral.collision_wall, ledger.collision_wall, 3e-4 * ledger.collision_wall);
  EXPECT_NEAR(integral.friction_wall, ledger.friction_wall, 3e-4 * ledger.friction_wall);
}

// A host that integrates the grains itself by velocity Verlet, asking pdem
// for the forces at the state it hands over, follows pdem's own steps to
// round-off (both without the onset impulse, which only a step applies), and
// pdem reuses its neighbour list between the calls as its own steps do.
TEST(HostIntegration, FollowsPdemsOwnSteps) {
  pdem::SystemConfig config = dense_box(InstructionSet::scalar);  // one order of operations for both
  config.contact.onset_correction = false;
  config.contact.gamma_t = 0.0;  // no spin to integrate on the host's side
  config.walls = pdem::box_wall_list({0.03, 0.03, 0.04});
  pdem::System own(config), host(config);
  pdem::testing::add_random_grains(own, 150, 0.0025, 6e-4, 0.998, 0.5, 0.0, 17, 0.0, 0.002);
  for (pdem::ParticleState p : pdem::testing::grain_states(own)) host.add_particle(p);
  const std::size_t n = own.size();
  const double dt = 2e-7, g = config.gravity;
  std::vector<double> x = positions_of(host), v(3 * n), inv_mass(n), f = forces_of(host);
  host.get_velocities(v), host.get_masses(inv_mass);
  for (double& m : inv_mass) m = 1.0 / m;
  // pdem's own expressions (scalar_kernels.cpp), so that the two agree to the last bit where their sums do.
  for (int step = 0; step < 2000; ++step) {
    own.step(dt);
    for (std::size_t k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c) {
        const double a = f[3 * k + c] * inv_mass[k] - (c == 2 ? g : 0.0);
        x[3 * k + c] = x[3 * k + c] + dt * (v[3 * k + c] + 0.5 * dt * a);
        v[3 * k + c] += dt * a;  // predicted; corrected below with the new forces
      }
    host.set_positions(x), host.set_velocities(v);
    const std::vector<double> f_new = forces_of(host);
    for (std::size_t k = 0; k < 3 * n; ++k) v[k] = v[k] + (0.5 * dt * inv_mass[k / 3]) * (f_new[k] - f[k]);
    f = f_new;
  }
  const std::vector<double> x_own = positions_of(own);
  double worst = 0.0;
  for (std::size_t k = 0; k < 3 * n; ++k) worst = std::max(worst, std::fabs(x[k] - x_own[k]));
  EXPECT_LT(worst, 1e-12);  // m, against grains of 2.5 mm
  EXPECT_LE(host.neighbor_list_builds(), own.neighbor_list_builds() + 1);
  EXPECT_GT(own.contacts().size(), 50u);
}

}  // namespace
