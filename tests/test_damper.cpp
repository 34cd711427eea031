// The damper driver: the empty enclosure against the exact FRF at default
// settings, stationary detection on elastic beds (stationary below one g,
// flagged where they keep taking up energy), the per-cycle energy balance of
// the paper's damper, and the prescribed (shaker) mode's effective mass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measurement.hpp"
#include "pdem/hertz.hpp"
#include "sdof.hpp"

namespace {

using pdem::damper::PointResult;
using pdem::damper::Scene;

Scene empty_enclosure(double tolerance) {
  Scene s;
  s.grains.count = 0;
  s.run.tolerance = tolerance;
  s.run.max_cycles = 5000;
  return s;
}

double analytic(const Scene& s, double f) {
  return s.drive.amplitude * pdem::damper::sdof_amplitude_ratio(s.enclosure.mass, s.enclosure.spring, s.enclosure.dashpot, f);
}

TEST(EmptyEnclosure, ReproducesTheAnalyticFrequencyResponseAtDefaultSettings) {
  // The drive starts on the linear steady state, so no free oscillation
  // (decay time 2M/C = 0.62 s) is left to beat with the drive: at the
  // default settings the amplitude is that of the closed form up to velocity
  // Verlet's error at 20000 steps per period, (2 pi / 20000)^2 ~ 1e-7, here
  // bounded at 1e-5 (the issue asks 0.2 %), at frequencies across 1 to 30 Hz
  // that include the resonance and its flanks.
  const Scene s;  // the paper's defaults
  Scene empty = s;
  empty.grains.count = 0;
  for (const double f : {1.0, 2.3, 4.7, 8.9, 13.3, 14.9, 15.07, 15.16, 15.31, 16.2, 19.6, 26.4, 30.0}) {
    const PointResult r = pdem::damper::run_point(empty, f);
    EXPECT_TRUE(r.converged) << f;
    EXPECT_NEAR(r.z_amp / analytic(empty, f), 1.0, 1e-5) << "f = " << f;
    EXPECT_NEAR(r.z_amp_empty / analytic(empty, f), 1.0, 1e-12);
    // Stationary in energy too: the base's work per cycle is what the
    // dashpot dissipates.
    EXPECT_LT(r.stored_change_ratio, 1e-4) << "f = " << f;
    EXPECT_NEAR(r.W_base, r.E_dashpot, 1e-4 * r.W_base) << "f = " << f;
  }
}

// The paper's 250 grains with no dissipation (gamma_n = gamma_t = 0), run
// for at most 30 cycles.
Scene elastic_bed() {
  Scene s;
  s.contact.gamma_n = 0.0;
  s.contact.gamma_t = 0.0;
  s.run.max_cycles = 30;
  return s;
}

TEST(StationaryDetection, AnElasticBedRidingBelowOneGIsTheMassCorrectedOscillator) {
  // gamma_n = gamma_t = 0 and N = 250 at 5 Hz: the enclosure's peak
  // acceleration (5 m/s^2) stays below g and the bed rides the floor as one
  // mass: the response is the M + m_p oscillator's. What is left is the
  // grains' own elastic motion, which nothing damps: it rattles the
  // enclosure (measured: +1.0 % on the per-cycle half range) and trades
  // energy with it against a work per cycle of only 0.3 mJ (measured: a
  // stored change of 0.95 of the work over the window), so the point is
  // flagged as not stationary.
  const Scene s = elastic_bed();
  const PointResult r = pdem::damper::run_point(s, 5.0);
  std::printf("elastic bed at 5 Hz: z_amp / z_amp(M + m_p) = %.5f, stored change / work = %.3g, converged %d\n",
              r.z_amp / r.z_amp_mass_corrected, r.stored_change_ratio, r.converged);
  EXPECT_NEAR(r.z_amp / r.z_amp_mass_corrected, 1.0, 0.02);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.stored_change_ratio, s.run.tolerance);
}

TEST(StationaryDetection, FlagsAnElasticBedThatKeepsTakingUpEnergy) {
  // gamma_n = gamma_t = 0 at 8 Hz: the bed leaves the floor each cycle and,
  // with nothing to dissipate it, heats up: the work put in goes into the
  // grains' motion, not the dashpot. The point is not stationary and must
  // say so, with the stored share of the work above the tolerance.
  const Scene s = elastic_bed();
  const PointResult r = pdem::damper::run_point(s, 8.0);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.stored_change_ratio, s.run.tolerance);
  EXPECT_GT(r.W_base, r.E_dashpot);
}

TEST(StationaryDetection, ReportsNotConvergedAtTheCycleLimit) {
  // A tolerance below what the discrete start leaves (velocity Verlet's
  // steady state differs from the closed form's by ~1e-8 at resonance, so
  // the stored energy still moves by that share of the work): the run stops
  // at its cycle limit and says it did not converge.
  Scene s = empty_enclosure(1e-12);
  s.run.max_cycles = 20;
  const PointResult r = pdem::damper::run_point(s, 15.16);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.cycles, 20);
}

TEST(PaperDamper, PerCycleEnergyBalanceInTheStationaryState) {
  // N = 250 at 15 Hz, the paper's optimum device, default measurement
  // settings: the base's work per cycle equals what the dashpot, collisions
  // and friction dissipate, within 1 % (what is left is the change of stored
  // energy between the first and last measured cycle, ~0.5 % here).
  Scene s;
  s.run.max_cycles = 40;
  const PointResult r = pdem::damper::run_point(s, 15.0);
  const double dissipated = r.E_dashpot + r.E_coll + r.E_fric;
  std::printf("paper damper at 15 Hz: z_amp %.5g m (empty %.5g), W_base %.5g J, dashpot %.5g, coll %.5g, fric %.5g, "
              "residual %.3g J over %lld cycles, bed %.4g m\n",
              r.z_amp, r.z_amp_empty, r.W_base, r.E_dashpot, r.E_coll, r.E_fric, r.ledger_residual,
              static_cast<long long>(r.cycles), r.bed_height);
  EXPECT_TRUE(r.settled);
  EXPECT_NEAR(r.W_base / dissipated, 1.0, 0.01);
  EXPECT_GT(r.E_coll, 0.0);
  EXPECT_GT(r.E_fric, 0.0);
  EXPECT_GT(r.E_coll_wall, 0.0);
  EXPECT_LT(r.E_coll_wall, r.E_coll);
  // The grains attenuate: far below the empty enclosure's 0.115 m at 15 Hz.
  EXPECT_LT(r.z_amp, 0.5 * r.z_amp_empty);
  // The whole run's ledger: velocity Verlet's elastic-energy error, below
  // 2.25 (dt/t_c)^2 of the collisional loss (tests/test_ledger.cpp), with t_c
  // that of the fastest impacts, at about twice the enclosure's peak speed.
  const double fastest = 2.0 * r.z_amp * 2.0 * std::numbers::pi * r.f;
  const double t_c = pdem::hertz_contact_time(0.5 * s.grains.mass, s.contact.kn, fastest);
  EXPECT_LT(std::fabs(r.ledger_residual), 2.25 * std::pow(r.dt / t_c, 2) * r.E_coll * static_cast<double>(r.cycles));
}

TEST(PrescribedMode, BedMovesAsARigidMassBelowOneG) {
  // Shaken at 4.5 mm and 4 Hz the box's peak acceleration (2.8 m/s^2) stays
  // below g: the bed rides with the floor, its effective mass is the grains'
  // mass and it absorbs almost nothing. The energy per cycle and the loss
  // part obey W = pi A^2 w^2 M_loss by construction of the measurement.
  Scene s;
  s.grains.count = 60;
  s.drive.mode = "prescribed";
  s.run.block_cycles = 2;
  s.run.tolerance = 0.05;
  s.run.max_cycles = 8;
  const double f = 4.0, w = 2 * std::numbers::pi * f;
  const PointResult r = pdem::damper::run_point(s, f);
  const double grains_mass = 60 * s.grains.mass;
  EXPECT_NEAR(r.z_amp, s.drive.amplitude, 1e-12);
  EXPECT_NEAR(r.M_eff / grains_mass, 1.0, 0.02);
  EXPECT_LT(std::fabs(r.M_loss), 0.02 * grains_mass);
  EXPECT_NEAR(r.W_grains, std::numbers::pi * s.drive.amplitude * s.drive.amplitude * w * w * r.M_loss,
              1e-3 * std::fabs(r.W_grains) + 1e-9);
}

}  // namespace
