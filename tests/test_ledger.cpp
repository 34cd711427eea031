// SPDX-License-Identifier: MIT
// The energy ledger closes (docs/physics.md, The energy ledger) in a dissipative, rotating,
// walled scene under gravity with a moving floor, and its residual falls at
// the scheme's order as the step is refined.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstdio>

#include "pdem/hertz.hpp"
#include "random_grains.hpp"

namespace {

struct LedgerRun {
  pdem::EnergyLedger ledger;
  double dt;
};

// 40 grains in the paper's box, the floor shaken at 4.5 mm and 15 Hz: impacts
// on floor, walls and each other, friction, spin; run for 0.03 s.
LedgerRun shaken_box(double steps_per_contact, double duration = 0.03, bool onset_correction = true) {
  pdem::SystemConfig config;  // the paper's box and contact law
  config.contact.onset_correction = onset_correction;
  pdem::System system(config);
  const double radius = 0.003, mass = 9.08e-4;
  pdem::testing::add_random_grains(system, 40, radius, mass, 1.1, 0.3, 100.0, 3, 0.0);
  const double amplitude = 0.0045, omega = 2 * std::numbers::pi * 15.0;
  // The floor starts at its lowest point minus nothing: z_f = A (cos(w t) - 1).
  auto floor_height = [&](double t) { return amplitude * (std::cos(omega * t) - 1.0); };
  auto floor_velocity = [&](double t) { return -amplitude * omega * std::sin(omega * t); };
  system.set_floor(floor_height(0.0), floor_velocity(0.0));
  const double dt = pdem::hertz_contact_time(0.5 * mass, config.contact.kn, 1.0) / steps_per_contact;
  const auto steps = static_cast<long>(std::llround(duration / dt));
  for (long k = 1; k <= steps; ++k) system.step(dt, floor_height(k * dt), floor_velocity(k * dt));
  return {system.ledger(), dt};
}

void print(const char* label, const pdem::EnergyLedger& e) {
  std::printf("%s: wall work %.6g J, D_coll %.6g + %.6g J, D_fric %.6g + %.6g J, residual %.3g J (%.3g of throughput)\n",
              label, e.wall_work, e.collision_grain, e.collision_wall, e.friction_grain, e.friction_wall, e.residual(),
              e.residual() / e.throughput());
}

TEST(Ledger, ClosesWithinTheIntegratorsElasticEnergyErrorAtOneHundredStepsPerContact) {
  const LedgerRun run = shaken_box(100, 0.1);
  const pdem::EnergyLedger& e = run.ledger;
  print("ledger at t_c/100, 0.1 s", e);
  // Every channel carries energy in this scene.
  EXPECT_GT(e.wall_work, 0.0);
  EXPECT_GT(e.collision_grain, 0.0);
  EXPECT_GT(e.collision_wall, 0.0);
  EXPECT_GT(e.friction_grain, 0.0);
  EXPECT_GT(e.friction_wall, 0.0);
  EXPECT_GT(e.kinetic_rotational, 0.0);
  // The transfers are booked as the integrator applies them, so the residual
  // is velocity Verlet's error in the elastic energy. In a damped Hertz
  // collision that error does not cancel between approach and rebound; the
  // two-body collision measures it as 1.0 to 1.3 (1 - e^3) (dt/t_c)^2 of the
  // energy in (pdem collide, e from 0.56 to 0.94), and since the collisional
  // loss is (1 - e^2) of it and (1 - e^3)/(1 - e^2) <= 1.5, the residual stays
  // below 2.25 (dt/t_c)^2 D_coll, with t_c that of the fastest (1 m/s) impacts.
  const double dt_over_tc = 1.0 / 100.0;
  EXPECT_LT(std::fabs(e.residual()), 2.25 * dt_over_tc * dt_over_tc * (e.collision_grain + e.collision_wall));
}

TEST(Ledger, ClosesToOnePartPerMillionAtEightHundredStepsPerContact) {
  const pdem::EnergyLedger e = shaken_box(800, 0.02).ledger;
  print("ledger at t_c/800, 0.02 s", e);
  EXPECT_LT(std::fabs(e.residual()), 1e-6 * e.throughput());
}

// Velocity Verlet's residual falls as dt^2: the plain scheme, without the
// onset correction (measured orders 2.09 and 1.95 from t_c/100 to t_c/400).
TEST(Ledger, ResidualFallsAtSecondOrder) {
  const double r1 = std::fabs(shaken_box(100, 0.01, false).ledger.residual());
  const double r2 = std::fabs(shaken_box(200, 0.01, false).ledger.residual());
  const double r4 = std::fabs(shaken_box(400, 0.01, false).ledger.residual());
  const double order_1 = std::log2(r1 / r2), order_2 = std::log2(r2 / r4);
  std::printf("ledger residual at t_c/100, /200, /400: %.3g, %.3g, %.3g J; measured orders %.2f, %.2f\n", r1, r2, r4,
              order_1, order_2);
  EXPECT_GT(order_1, 1.5);
  EXPECT_GT(order_2, 1.5);
}

// The onset correction removes the part of that error made where contacts
// start, which does not cancel against the contacts' ends in a damped
// collision. What is left has two parts of opposite sign (the correction's
// own error and the smooth part's), so it no longer falls at one order;
// measured 4.7x, 8.1x and 2.4x smaller than without at t_c/100, /200 and
// /400. Asserted: at least 1.5x smaller at each.
TEST(Ledger, OnsetCorrectionLowersTheResidual) {
  for (const double steps_per_contact : {100.0, 200.0, 400.0}) {
    const double with = std::fabs(shaken_box(steps_per_contact, 0.01, true).ledger.residual());
    const double without = std::fabs(shaken_box(steps_per_contact, 0.01, false).ledger.residual());
    std::printf("t_c/%g: residual %.3g J with the onset correction, %.3g J without\n", steps_per_contact, with, without);
    EXPECT_LT(1.5 * with, without) << "t_c/" << steps_per_contact;
  }
}

}  // namespace
