// Normal restitution of viscoelastic spheres against an independent
// high-accuracy solution of the one-dimensional collision ODE.
#include <gtest/gtest.h>

#include <cmath>

#include "collision.hpp"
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
  // PHYSICS.md: beyond x ~ 0.2 the end criterion changes e by more than 1 %.
  const double with_clamp = kernel_restitution(false, 1.0, 1e4, true);
  const double without = kernel_restitution(false, 1.0, 1e4, false);
  EXPECT_GT(std::fabs(with_clamp - without) / without, 0.01);
}

// The advice a damper run prints: measured at the scene's step against 1/16
// of it. At the automatic t_c / 25 the restitution error is a few 1e-4. It
// is one collision's: the error depends on where in a step the contact
// begins, so a coarser step need not show a larger one.
TEST(TimeStepAdvice, MeasuresTheErrorOfTheSceneStep) {
  pdem::damper::Scene s;
  const auto automatic = pdem::damper::time_step_advice(s);
  EXPECT_NEAR(automatic.contact_time / automatic.dt, 25.0, 1.0);
  EXPECT_GT(automatic.e_n_error, 1e-6);
  EXPECT_LT(automatic.e_n_error, 1e-3);
  EXPECT_LT(automatic.residual_fraction, 1e-3);
  s.run.dt = 2.5 * automatic.dt;
  const auto coarse = pdem::damper::time_step_advice(s);
  EXPECT_EQ(coarse.dt, s.run.dt);
  EXPECT_GT(coarse.e_n_error, 1e-6);
  EXPECT_LT(coarse.e_n_error, 5e-3);
  EXPECT_GT(coarse.residual_fraction, automatic.residual_fraction);
}

}  // namespace
