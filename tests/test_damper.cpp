// The damper driver: the empty enclosure against the exact FRF, stationary
// detection on a damped linear case, the per-cycle energy balance of the
// paper's damper, and the prescribed (shaker) mode's effective mass.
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

TEST(EmptyEnclosure, ReproducesTheAnalyticFrequencyResponse) {
  // The transient (decay rate C / 2M = 1.6 /s) is left to die out by the
  // stationary detection at tolerance 1e-4; velocity Verlet at 20000 steps
  // per period adds ~1e-7. The bound is 0.2 %.
  const Scene s = empty_enclosure(1e-4);
  for (const double f : {5.0, 14.0, 15.16, 16.0, 25.0}) {
    const PointResult r = pdem::damper::run_point(s, f);
    EXPECT_TRUE(r.converged) << f;
    EXPECT_NEAR(r.z_amp / analytic(s, f), 1.0, 2e-3) << "f = " << f;
    EXPECT_NEAR(r.z_amp_empty / analytic(s, f), 1.0, 1e-12);
    // The ledger per cycle: the base's work is what the dashpot dissipates
    // plus what the (decaying) transient leaves stored.
    EXPECT_NEAR(r.W_base, r.E_dashpot + r.stored_change, 1e-3 * r.W_base) << "f = " << f;
  }
}

TEST(StationaryDetection, ConvergesOnADampedLinearCaseAndStopsWhenTheAnswerIsKnown) {
  // Started from rest, the enclosure's transient decays as exp(-1.6 t). A
  // loose tolerance stops early with a larger error, a tight one runs longer
  // and lands closer; both say they converged, within about their tolerance.
  const double f = 14.0;
  const PointResult loose = pdem::damper::run_point(empty_enclosure(3e-2), f);
  const PointResult tight = pdem::damper::run_point(empty_enclosure(1e-4), f);
  const Scene s = empty_enclosure(0);
  const double exact = analytic(s, f);
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(tight.converged);
  EXPECT_LT(loose.cycles, tight.cycles);
  EXPECT_LT(std::fabs(tight.z_amp / exact - 1.0), 1e-3);
  EXPECT_LT(std::fabs(loose.z_amp / exact - 1.0), 0.1);
  EXPECT_LT(std::fabs(tight.z_amp / exact - 1.0), std::fabs(loose.z_amp / exact - 1.0));
}

TEST(StationaryDetection, ReportsNotConvergedAtTheCycleLimit) {
  Scene s = empty_enclosure(1e-6);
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
