// SPDX-License-Identifier: MIT
// Normal restitution of viscoelastic spheres against an independent
// high-accuracy solution of the one-dimensional collision ODE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "collision.hpp"
#include "scene.hpp"
#include "pdem/error.hpp"
#include "reference_collision.hpp"

namespace {

using pdem::damper::CollisionSetup;
using pdem::damper::Scene;

double kernel_restitution(bool wall, double speed, double gamma_n, bool clamp) {
  Scene scene;
  scene.contact.gamma_n = gamma_n;
  scene.contact.clamp = clamp;
  CollisionSetup setup;
  setup.wall = wall;
  setup.normal_speed = speed;
  setup.steps_per_contact = 1000;
  return pdem::damper::run_collision(scene, setup).e_n;
}

TEST(ReferenceCollision, ConvergedToFarBelowTheTestTolerance) {
  // The reference itself: halving its step changes e by less than 1e-7,
  // three orders of magnitude below the 1e-4 the kernel is held to.
  const Scene scene;
  for (const bool clamp : {true, false}) {
    const auto coarse = pdem::testing::reference_collision(0.5 * scene.grains.mass, scene.contact.kn, 1e4, clamp, 1.0, 20000);
    const auto fine = pdem::testing::reference_collision(0.5 * scene.grains.mass, scene.contact.kn, 1e4, clamp, 1.0, 40000);
    EXPECT_NEAR(coarse.restitution, fine.restitution, 1e-7);
  }
}

TEST(ReferenceCollision, AgreesWithTheSmallDampingSeries) {
  // e = 1 - C1 x + C2 x^2 for small x (Schwager and Poeschel 2008); at x ~ 0.03
  // the next term is O(x^3) ~ 3e-5.
  const Scene scene;
  const double m_eff = 0.5 * scene.grains.mass;
  const double gamma_n = 1000.0, v0 = 0.1;
  const double x = gamma_n / scene.contact.kn * std::pow(scene.contact.kn / m_eff, 0.4) * std::pow(v0, 0.2);
  const double series = 1.0 - 1.153449 * x + 0.798267 * x * x;
  const auto ref = pdem::testing::reference_collision(m_eff, scene.contact.kn, gamma_n, false, v0, 20000);
  EXPECT_NEAR(ref.restitution, series, 5.0 * x * x * x);
}

TEST(NormalRestitution, MatchesReferenceAcrossSpeedsDampingAndClamp) {
  const Scene scene;
  for (const bool wall : {false, true}) {
    const double m_eff = wall ? scene.grains.mass : 0.5 * scene.grains.mass;
    for (const bool clamp : {true, false}) {
      for (const double gamma_n : {0.0, 1000.0, 3660.0, 1e4}) {
        for (const double v0 : {0.01, 0.1, 1.0, 5.0}) {
          const double reference =
              pdem::testing::reference_collision(m_eff, scene.contact.kn, gamma_n, clamp, v0, 20000).restitution;
          EXPECT_NEAR(kernel_restitution(wall, v0, gamma_n, clamp), reference, 1e-4)
              << (wall ? "wall" : "pair") << " clamp=" << clamp << " gamma_n=" << gamma_n << " v0=" << v0;
        }
      }
    }
  }
}

TEST(NormalRestitution, ClampChangesRestitutionAtStrongDamping) {
  // The physics reference: beyond x ~ 0.2 the end criterion changes e by more than 1 %.
  const double with_clamp = kernel_restitution(false, 1.0, 1e4, true);
  const double without = kernel_restitution(false, 1.0, 1e4, false);
  EXPECT_GT(std::fabs(with_clamp - without) / without, 0.01);
}

// The advice a damper run prints: measured at the scene's step, the contact
// starting at 8 phases within it, against 1/16 of the step. The restitution
// error is made where the force switches on inside a step. Measured at the
// automatic t_c / 25 and at 2.5 times that step (AMD EPYC, g++ 12):
// with the onset correction, e_n 5.0e-4 and 1.8e-3, residual 1.4e-3 and
// 1.3e-2; without, e_n 1.9e-3 and 1.0e-2, residual 1.1e-3 and 7.6e-3. The
// bounds allow a factor 2.5 around the measured errors and an order of
// convergence between 1 and 3.
TEST(TimeStepAdvice, BoundsTheErrorOfTheSceneStepOverImpactPhases) {
  for (const bool onset_correction : {true, false}) {
    pdem::damper::Scene s;
    s.contact.onset_correction = onset_correction;
    const double e_n_error = onset_correction ? 5.0e-4 : 1.9e-3;
    const double residual = onset_correction ? 1.4e-3 : 1.1e-3;
    const auto automatic = pdem::damper::time_step_advice(s);
    EXPECT_NEAR(automatic.contact_time / automatic.dt, 25.0, 1.0);
    EXPECT_GT(automatic.e_n_error, e_n_error / 2.5) << onset_correction;
    EXPECT_LT(automatic.e_n_error, e_n_error * 2.5) << onset_correction;
    EXPECT_GT(automatic.residual_fraction, residual / 2.5) << onset_correction;
    EXPECT_LT(automatic.residual_fraction, residual * 2.5) << onset_correction;
    s.run.dt = 2.5 * automatic.dt;
    const auto coarse = pdem::damper::time_step_advice(s);
    EXPECT_EQ(coarse.dt, s.run.dt);
    EXPECT_GT(coarse.e_n_error / automatic.e_n_error, 2.5) << onset_correction;
    EXPECT_LT(coarse.e_n_error / automatic.e_n_error, std::pow(2.5, 3.0)) << onset_correction;
    EXPECT_GT(coarse.residual_fraction, automatic.residual_fraction) << onset_correction;
  }
}

// At t_c / 100, over pairs and walls, damping from weak to beyond the
// paper's, speeds from 1 cm/s to 5 m/s and 8 phases of the contact's start
// within the step: the onset correction (contact_law.hpp) keeps restitution
// within 1.2e-4 of the reference (measured worst 9.9e-5, at gamma_n = 1e4
// and 5 m/s; 3.1e-4 without), and at most half the error without it. The
// ledger residual stays below (dt / t_c)^2 = 1e-4 of the collision's energy,
// the order of velocity Verlet's error in the smooth part of a damped
// collision (test_ledger.cpp; measured worst 6.5e-5, 1.2e-4 without).
TEST(OnsetCorrection, KeepsRestitutionWithinOneInTenThousandAtOneHundredStepsPerContact) {
  double worst[2] = {0.0, 0.0}, worst_residual[2] = {0.0, 0.0};
  for (const bool wall : {false, true}) {
    for (const double gamma_n : {1000.0, 3660.0, 1e4}) {
      double error[2] = {0.0, 0.0}, residual[2] = {0.0, 0.0};  // over speeds and phases
      for (const double v0 : {0.01, 0.1, 1.0, 5.0}) {
        Scene scene;
        scene.contact.gamma_n = gamma_n;
        const double m_eff = wall ? scene.grains.mass : 0.5 * scene.grains.mass;
        const double reference =
            pdem::testing::reference_collision(m_eff, scene.contact.kn, gamma_n, true, v0, 20000).restitution;
        for (const bool onset_correction : {true, false}) {
          scene.contact.onset_correction = onset_correction;
          for (int phase = 0; phase < 8; ++phase) {
            CollisionSetup setup;
            setup.wall = wall;
            setup.normal_speed = v0;
            setup.steps_per_contact = 100.0;
            setup.start_phase = phase / 8.0;
            const auto r = pdem::damper::run_collision(scene, setup);
            error[onset_correction] = std::max(error[onset_correction], std::fabs(r.e_n - reference));
            residual[onset_correction] = std::max(residual[onset_correction], std::fabs(r.ledger_residual / r.E_in));
          }
        }
      }
      std::printf("%s, gamma_n %g: e_n error %.2g with the onset correction, %.2g without; residual %.2g and %.2g\n",
                  wall ? "wall" : "pair", gamma_n, error[1], error[0], residual[1], residual[0]);
      for (int k = 0; k < 2; ++k) worst[k] = std::max(worst[k], error[k]), worst_residual[k] = std::max(worst_residual[k], residual[k]);
    }
  }
  std::printf("t_c/100, with the onset correction and without: worst e_n error %.3g and %.3g, worst residual %.3g and %.3g\n",
              worst[1], worst[0], worst_residual[1], worst_residual[0]);
  EXPECT_LT(worst[1], 1.2e-4);
  EXPECT_LT(worst[1], 0.5 * worst[0]);
  EXPECT_LT(worst_residual[1], 1e-4);
}

// A contact that begins inside a step (start_phase) is the same collision:
// its contact time is counted from its start, and a fine step gives the same
// restitution whatever the phase: within 1e-5 at t_c / 2000, where the
// switch-on error, scaled as dt^1.5 from 5.0e-4 at t_c / 25, is below 1e-6.
TEST(TimeStepAdvice, StartPhaseShiftsOnlyTheContactsStart) {
  pdem::damper::Scene s;
  pdem::damper::CollisionSetup setup;
  setup.steps_per_contact = 2000.0;
  const auto at_zero = pdem::damper::run_collision(s, setup);
  setup.start_phase = 0.5;
  const auto at_half = pdem::damper::run_collision(s, setup);
  EXPECT_NEAR(at_half.e_n, at_zero.e_n, 1e-5);
  EXPECT_NEAR(at_half.t_contact, at_zero.t_contact, 2.0 * at_zero.dt);
  setup.start_phase = 1.0;
  EXPECT_THROW(pdem::damper::run_collision(s, setup), pdem::Error);
}

// run.accuracy: the coarsest step whose collision errors stay within it.
// Ten times the accuracy buys a step 2.4 times longer for the paper's
// grains with the onset correction (3.6x without: errors falling as dt^1.5
// to dt^2); the bounds allow orders 1 to 3. The advice at the chosen step, against
// dt / 16 rather than the search's t_c / 4000, agrees within 20 %.
TEST(AccuracyTimeStep, IsTheCoarsestStepWithinTheAccuracy) {
  pdem::damper::Scene s;
  s.run.accuracy = 1e-3;
  const double coarse = pdem::damper::accuracy_time_step(s);
  const auto advice = pdem::damper::time_step_advice(s);
  EXPECT_EQ(advice.dt, coarse);
  EXPECT_LE(advice.e_n_error, 1.2e-3);
  EXPECT_LE(advice.residual_fraction, 1.2e-3);
  s.run.accuracy = 1e-4;
  const double fine = pdem::damper::accuracy_time_step(s);
  EXPECT_GT(coarse / fine, std::pow(10.0, 1.0 / 3.0));
  EXPECT_LT(coarse / fine, 10.0);
  const auto fine_advice = pdem::damper::time_step_advice(s);
  EXPECT_LE(fine_advice.e_n_error, 1.2e-4);
  EXPECT_LE(fine_advice.residual_fraction, 1.2e-4);
  // One step (5 %) coarser misses the accuracy, or the search would have taken it.
  pdem::damper::Scene coarser = s;
  coarser.run.accuracy = 0.0;
  coarser.run.dt = 1.05 * fine;
  const auto missed = pdem::damper::time_step_advice(coarser);
  EXPECT_GT(std::max(missed.e_n_error, missed.residual_fraction), 0.8e-4);
}

// The search's own collisions are pdem's work, not the run that
// run.max_steps bounds: a small budget does not stop it.
TEST(AccuracyTimeStep, IsNotBoundedByTheRunsStepBudget) {
  pdem::damper::Scene s;
  s.run.accuracy = 1e-3;
  const double unbounded = pdem::damper::accuracy_time_step(s);
  s.run.max_steps = 1000;
  s.contact.mu = 0.31;  // another contact law: searched anew, not taken from the cache
  EXPECT_NO_THROW(pdem::damper::accuracy_time_step(s));
  EXPECT_NEAR(pdem::damper::accuracy_time_step(s) / unbounded, 1.0, 0.2);
}

TEST(AccuracyTimeStep, IsExclusiveWithRunDtAndBounded) {
  using pdem::damper::SceneError;
  EXPECT_THROW(pdem::damper::parse_scene("[run]\ndt = 1e-7\naccuracy = 1e-3\n", "scene"), SceneError);
  EXPECT_THROW(pdem::damper::parse_scene("[run]\naccuracy = 1e-6\n", "scene"), SceneError);
  EXPECT_THROW(pdem::damper::parse_scene("[run]\naccuracy = 0.2\n", "scene"), SceneError);
  // An override of one replaces the other, as for grains.mass and grains.density.
  pdem::damper::Scene s = pdem::damper::parse_scene("[run]\ndt = 1e-7\n", "scene");
  pdem::damper::apply_override(s, "run.accuracy=1e-3");
  EXPECT_EQ(s.run.dt, 0.0);
  pdem::damper::apply_override(s, "run.dt=2e-7");
  EXPECT_EQ(s.run.accuracy, 0.0);
  // "auto" keeps the accuracy: pdem check re-applies every resolved key.
  pdem::damper::apply_override(s, "run.accuracy=1e-3");
  pdem::damper::apply_override(s, "run.dt=auto");
  EXPECT_EQ(s.run.accuracy, 1e-3);
}

}  // namespace
