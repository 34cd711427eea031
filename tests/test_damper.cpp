// SPDX-License-Identifier: MIT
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

// The long reference of the optimum at 15 Hz (see the test below).
constexpr double reference_z_amp_15hz = 0.031903, reference_E_grains_15hz = 7.387;

// The paper's 250 grains with no dissipation (gamma_n = gamma_t = 0).
Scene elastic_bed() {
  Scene s;
  s.contact.gamma_n = 0.0;
  s.contact.gamma_t = 0.0;
  return s;
}

TEST(StationaryDetection, AnElasticBedRidingBelowOneGIsTheMassCorrectedOscillator) {
  // gamma_n = gamma_t = 0 and N = 250 at 5 Hz: the enclosure's peak
  // acceleration (5 m/s^2) stays below g and the bed rides the floor as one
  // mass: the response is the M + m_p oscillator's. What is left is the
  // grains' own elastic motion, which nothing damps: it rattles the
  // enclosure (measured: +1.0 % on the per-cycle half range). A bed that
  // cannot dissipate has no energy balance to judge: it is flagged.
  const Scene s = elastic_bed();
  const PointResult r = pdem::damper::run_point(s, 5.0);
  std::printf("elastic bed at 5 Hz: z_amp / z_amp(M + m_p) = %.5f, %s\n", r.z_amp / r.z_amp_mass_corrected,
              r.stationarity_reason.c_str());
  EXPECT_NEAR(r.z_amp / r.z_amp_mass_corrected, 1.0, 0.02);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stationarity, "energy");
}

TEST(StationaryDetection, FlagsAnElasticBedThatKeepsTakingUpEnergy) {
  // gamma_n = gamma_t = 0 at 14.35 Hz (the M + m_p resonance): the bed
  // leaves the floor each cycle and, with nothing to dissipate, heats up:
  // the work put in goes into the grains' motion, not only the dashpot
  // (from the linear start, 0.6 J a cycle until at about 115 cycles a grain
  // hits a wall too fast for the time step). Judged against the base's work
  // (some 30 J a cycle) it would pass; it is flagged, and stops at 40 cycles.
  Scene s = elastic_bed();
  s.run.max_cycles = 400;
  const PointResult r = pdem::damper::run_point(s, 14.35);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stationarity, "energy") << r.stationarity_reason;
  EXPECT_EQ(r.cycles, 40);
  // The stored energy's trend over the window, well beyond its noise
  // (measured: 0.59 J a cycle, two standard errors 0.14 J).
  EXPECT_GT(r.stored_trend, 0.3);
  EXPECT_GT(r.stored_trend, 3.0 * r.stored_trend_sem);
}

TEST(StationaryDetection, ReportsNotConvergedAtTheCycleLimit) {
  // The paper's damper at 15 Hz stopped at 20 cycles: the drive starts on
  // the linear steady state of M + m_p (55 mm in the first cycle), the
  // amplitude falls to 28 mm within 5 cycles and then climbs back to its
  // stationary 31.9 mm over some 15 more. At 20 cycles that approach is
  // still in the window: the point says it is not stationary and why.
  Scene s;
  s.run.start = "linear";
  s.run.max_cycles = 20;
  const PointResult r = pdem::damper::run_point(s, 15.0);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stationarity, "transient") << r.stationarity_reason;
  EXPECT_EQ(r.cycles, 20);
  EXPECT_FALSE(r.stationarity_reason.empty());
}

TEST(PaperDamper, DefaultSettingsMeetTheToleranceAgainstALongReference) {
  // N = 250 at 15 Hz, the paper's optimum device, at pdem's default
  // settings (run.tolerance = 0.01). The reference: cycles 101 to 300 of a
  // run that never stops early (perf/stationarity_study.py, AMD EPYC):
  // z_amp 31.903 mm and E_coll + E_fric 7.387 J a cycle, with standard
  // errors of 0.03 % and 0.02 % (batch means). A point that stops on its
  // transient (9 cycles gave 29.66 mm and 6.68 J) fails here. The base's
  // work per cycle equals what the dashpot, collisions and friction
  // dissipate, up to the stored energy's trend.
  const Scene s;
  const PointResult r = pdem::damper::run_point(s, 15.0);
  EXPECT_EQ(r.stationarity, "stationary") << r.stationarity_reason;
  EXPECT_NEAR(r.z_amp / reference_z_amp_15hz, 1.0, s.run.tolerance);
  EXPECT_NEAR(r.E_grains / reference_E_grains_15hz, 1.0, s.run.tolerance);
  // Its own error bar holds the reference (three standard errors of the
  // difference: on another instruction set the chaotic bed runs another
  // trajectory, and this stays a test that fails by chance 0.3 % of the time).
  EXPECT_LT(2.0 * r.z_amp_sem, s.run.tolerance * r.z_amp);
  EXPECT_NEAR(r.z_amp, reference_z_amp_15hz, 3.0 * std::hypot(r.z_amp_sem, 0.0003 * reference_z_amp_15hz));
  EXPECT_NEAR(r.E_grains, reference_E_grains_15hz, 3.0 * std::hypot(r.E_grains_sem, 0.0002 * reference_E_grains_15hz));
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
