// SPDX-License-Identifier: MIT
// pdem.h against the C++ System it wraps: the same collision through both,
// the refusals (status, text, nothing changed), and the contacts and
// whole-array calls. tests/consumer builds examples/ (C and Fortran programs among them) against
// the installed library.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pdem/pdem.h"
#include "pdem/system.hpp"

namespace {

// Two damped grains meeting obliquely inside a 5 cm box, without gravity.
struct Collision {
  std::vector<double> positions{0.02, 0.025, 0.025, 0.0262, 0.0252, 0.025};
  std::vector<double> velocities{0.5, 0.1, 0.0, -0.5, -0.1, 0.0};
  std::vector<double> radii{0.003, 0.003};
  std::vector<double> masses{9.08e-4, 9.08e-4};
};

pdem_system* make_c_system(const Collision& c) {
  pdem_config* config = nullptr;
  EXPECT_EQ(pdem_config_create(&config), PDEM_OK);
  EXPECT_EQ(pdem_config_clear_walls(config), PDEM_OK);
  const double walls[6][2][3] = {{{1, 0, 0}, {0, 0, 0}},    {{-1, 0, 0}, {0.05, 0, 0}}, {{0, 1, 0}, {0, 0, 0}},
                                 {{0, -1, 0}, {0, 0.05, 0}}, {{0, 0, 1}, {0, 0, 0}},     {{0, 0, -1}, {0, 0, 0.05}}};
  for (const auto& w : walls) EXPECT_EQ(pdem_config_add_wall(config, w[0], w[1], nullptr, nullptr), PDEM_OK);
  EXPECT_EQ(pdem_config_set(config, "gravity", 0.0), PDEM_OK);
  pdem_system* system = nullptr;
  EXPECT_EQ(pdem_system_create(config, &system), PDEM_OK);
  pdem_config_destroy(config);
  int32_t first = -1;
  EXPECT_EQ(pdem_add_particles(system, 2, c.positions.data(), c.velocities.data(), nullptr, c.radii.data(),
                               c.masses.data(), nullptr, &first),
            PDEM_OK);
  EXPECT_EQ(first, 0);
  return system;
}

TEST(CInterface, StepsAsTheSystemItWraps) {
  const Collision c;
  pdem_system* handle = make_c_system(c);
  pdem::SystemConfig config;
  config.walls = pdem::box_wall_list({0.05, 0.05, 0.05});
  config.gravity = 0.0;
  pdem::System system(config);
  for (int k = 0; k < 2; ++k) {
    pdem::ParticleState s;
    s.position = {c.positions[3 * k], c.positions[3 * k + 1], c.positions[3 * k + 2]};
    s.velocity = {c.velocities[3 * k], c.velocities[3 * k + 1], c.velocities[3 * k + 2]};
    s.radius = c.radii[k], s.mass = c.masses[k];
    system.add_particle(s);
  }
  ASSERT_EQ(pdem_run(handle, 1e-7, 3000), PDEM_OK);
  for (int k = 0; k < 3000; ++k) system.step(1e-7);
  std::vector<double> x(6), v(6), x_cpp(6), v_cpp(6);
  ASSERT_EQ(pdem_get_positions(handle, 2, x.data()), PDEM_OK);
  ASSERT_EQ(pdem_get_velocities(handle, 2, v.data()), PDEM_OK);
  system.get_positions(x_cpp), system.get_velocities(v_cpp);
  EXPECT_EQ(x, x_cpp);
  EXPECT_EQ(v, v_cpp);
  pdem_ledger ledger;
  ASSERT_EQ(pdem_get_ledger(handle, &ledger), PDEM_OK);
  const pdem::EnergyLedger expected = system.ledger();
  EXPECT_EQ(ledger.collision_grain, expected.collision_grain);
  EXPECT_EQ(ledger.friction_grain, expected.friction_grain);
  EXPECT_EQ(ledger.residual, expected.residual());
  EXPECT_GT(ledger.collision_grain, 0.0);
  double time = 0.0;
  int64_t steps = 0;
  ASSERT_EQ(pdem_time(handle, &time), PDEM_OK);
  ASSERT_EQ(pdem_steps(handle, &steps), PDEM_OK);
  EXPECT_EQ(steps, 3000);
  EXPECT_NEAR(time, 3e-4, 1e-15);
  pdem_system_destroy(handle);
}

TEST(CInterface, RefusesWithAStatusAndTextAndChangesNothing) {
  const Collision c;
  pdem_system* system = make_c_system(c);
  std::vector<double> before(6), after(6);
  ASSERT_EQ(pdem_get_positions(system, 2, before.data()), PDEM_OK);

  EXPECT_EQ(pdem_get_positions(system, 3, after.data()), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pdem_last_error()).find("count must equal the number of grains, 2 (got 3)"), std::string::npos)
      << pdem_last_error();
  std::vector<double> outside = before;
  outside[2] = -0.01;  // grain 0 below the floor
  EXPECT_EQ(pdem_set_positions(system, 2, outside.data()), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pdem_last_error()).find("grain 0"), std::string::npos) << pdem_last_error();
  ASSERT_EQ(pdem_get_positions(system, 2, after.data()), PDEM_OK);
  EXPECT_EQ(after, before);

  EXPECT_EQ(pdem_run(system, 1.0, 1), PDEM_ERROR_INVALID_ARGUMENT);  // above the contact time
  EXPECT_NE(std::string(pdem_last_error()).find("time step dt must be"), std::string::npos) << pdem_last_error();
  EXPECT_EQ(pdem_get_positions(nullptr, 2, after.data()), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(pdem_get_positions(system, 2, nullptr), PDEM_ERROR_INVALID_ARGUMENT);

  // A bad grain among those added: none is added.
  std::vector<double> x{0.01, 0.01, 0.01, 0.04, 0.04, 0.04}, r{0.003, -1.0}, m{1e-3, 1e-3};
  EXPECT_EQ(pdem_add_particles(system, 2, x.data(), nullptr, nullptr, r.data(), m.data(), nullptr, nullptr),
            PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pdem_last_error()).find("grain 1 of those added"), std::string::npos) << pdem_last_error();
  int64_t count = 0;
  ASSERT_EQ(pdem_particle_count(system, &count), PDEM_OK);
  EXPECT_EQ(count, 2);

  pdem_config* config = nullptr;
  ASSERT_EQ(pdem_config_create(&config), PDEM_OK);
  EXPECT_EQ(pdem_config_set(config, "contact.k_n", 1.0), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pdem_last_error()).find("unknown setting \"contact.k_n\"; the settings are contact.kn"),
            std::string::npos)
      << pdem_last_error();
  EXPECT_EQ(pdem_config_set(config, "ledger", 0.5), PDEM_ERROR_INVALID_ARGUMENT);
  double ledger = -1.0;
  ASSERT_EQ(pdem_config_get(config, "ledger", &ledger), PDEM_OK);
  EXPECT_EQ(ledger, 1.0);
  // threads: 0 (one per processor, as run.threads in a scene) to 256.
  EXPECT_EQ(pdem_config_set(config, "threads", 0.0), PDEM_OK);
  EXPECT_EQ(pdem_config_set(config, "threads", -1.0), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(pdem_last_error()).find("threads must be an integer in [0, 256]"), std::string::npos)
      << pdem_last_error();
  EXPECT_EQ(pdem_config_set(config, "threads", 257.0), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(pdem_config_set_periodic(config, 3, 0.0, 1.0), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(pdem_config_set(config, "contact.mu", -1.0), PDEM_OK);  // checked where the system is made
  pdem_system* refused = nullptr;
  EXPECT_EQ(pdem_system_create(config, &refused), PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(refused, nullptr);
  EXPECT_NE(std::string(pdem_last_error()).find("contact.mu must be finite and in [0, inf)"), std::string::npos)
      << pdem_last_error();
  pdem_config_destroy(config);
  pdem_system_destroy(system);
}

TEST(CInterface, ContactsAndDissipationRatesAsTheSystemGivesThem) {
  const Collision c;
  pdem_system* system = make_c_system(c);
  int64_t count = -1;
  // Run into the contact.
  for (int k = 0; k < 400 && count <= 0; ++k) {
    ASSERT_EQ(pdem_run(system, 1e-7, 10), PDEM_OK);
    ASSERT_EQ(pdem_get_contacts(system, 0, &count, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                                nullptr, nullptr),
              PDEM_OK);
  }
  ASSERT_EQ(count, 1);
  int32_t particle = -1, other = -1, wall = 0;
  double overlap = 0, normal[3], normal_force = 0, tangential[3], collision = 0, friction = 0;
  ASSERT_EQ(pdem_get_contacts(system, 1, &count, &particle, &other, &wall, &overlap, normal, &normal_force, tangential,
                              &collision, &friction),
            PDEM_OK);
  EXPECT_EQ(particle, 0);
  EXPECT_EQ(other, 1);
  EXPECT_EQ(wall, -1);
  EXPECT_GT(overlap, 0.0);
  // The pair's forces are the grains' forces.
  std::vector<double> f(6);
  ASSERT_EQ(pdem_get_forces(system, 2, f.data()), PDEM_OK);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(normal_force * normal[k] + tangential[k], f[k], 1e-12 * normal_force);
    EXPECT_NEAR(f[3 + k], -f[k], 1e-12 * normal_force);
  }
  std::vector<double> rates(8);
  ASSERT_EQ(pdem_get_dissipation_rates(system, 2, rates.data()), PDEM_OK);
  EXPECT_DOUBLE_EQ(rates[0] + rates[4], collision);
  EXPECT_DOUBLE_EQ(rates[1] + rates[5], friction);
  EXPECT_EQ(rates[2] + rates[3] + rates[6] + rates[7], 0.0);
  int walls = 0;
  ASSERT_EQ(pdem_wall_count(system, &walls), PDEM_OK);
  EXPECT_EQ(walls, 6);
  std::vector<double> loads(3 * walls);
  EXPECT_EQ(pdem_get_wall_loads(system, walls, loads.data(), nullptr, nullptr), PDEM_OK);
  EXPECT_EQ(pdem_get_wall_loads(system, 5, loads.data(), nullptr, nullptr), PDEM_ERROR_INVALID_ARGUMENT);
  pdem_system_destroy(system);
}

// Two grains resting on the floor and on each other: three contacts, which
// a smaller capacity refuses, still giving their number.
TEST(CInterface, RefusesASmallerCapacityAndGivesTheCount) {
  pdem_config* config = nullptr;
  ASSERT_EQ(pdem_config_create(&config), PDEM_OK);
  pdem_system* system = nullptr;
  ASSERT_EQ(pdem_system_create(config, &system), PDEM_OK);
  pdem_config_destroy(config);
  const double x[6] = {0.015, 0.018, 0.00299, 0.02099, 0.018, 0.00299}, r[2] = {0.003, 0.003}, m[2] = {9e-4, 9e-4};
  ASSERT_EQ(pdem_add_particles(system, 2, x, nullptr, nullptr, r, m, nullptr, nullptr), PDEM_OK);
  int64_t count = -1;
  int32_t particle[3], other[3];
  EXPECT_EQ(pdem_get_contacts(system, 2, &count, particle, other, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                              nullptr),
            PDEM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(count, 3);
  EXPECT_NE(std::string(pdem_last_error()).find("capacity 2 is below the 3 contacts"), std::string::npos)
      << pdem_last_error();
  ASSERT_EQ(pdem_get_contacts(system, 3, &count, particle, other, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr,
                              nullptr),
            PDEM_OK);
  int pairs = 0;
  for (int k = 0; k < 3; ++k) pairs += other[k] >= 0 ? 1 : 0;
  EXPECT_EQ(pairs, 1);
  pdem_system_destroy(system);
}

// An unstable step: a status, the guard's text, and a system that refuses further steps.
TEST(CInterface, AnUnstableStepReportsAndStopsTheSystem) {
  Collision c;
  c.velocities = {80.0, 0.0, 0.0, -80.0, 0.0, 0.0};  // far beyond max_impact_speed at this step
  pdem_system* system = make_c_system(c);
  double dt = 0.0;
  ASSERT_EQ(pdem_max_time_step(system, &dt), PDEM_OK);
  int status = PDEM_OK;
  for (int k = 0; k < 2000 && status == PDEM_OK; ++k) status = pdem_run(system, dt, 1);
  EXPECT_EQ(status, PDEM_ERROR_UNSTABLE);
  EXPECT_NE(std::string(pdem_last_error()).find("overlap of grain"), std::string::npos) << pdem_last_error();
  EXPECT_EQ(pdem_run(system, dt, 1), PDEM_ERROR_UNSTABLE);
  pdem_system_destroy(system);
}

}  // namespace
