// SPDX-License-Identifier: MIT
// Oblique impacts of a sphere on a wall: the sliding regime against the
// Coulomb impulse relations, the rolling condition in the sticking regime, and
// the frictional dissipation against the energy balance.
#include <gtest/gtest.h>

#include <cmath>

#include "collision.hpp"

namespace {

using pdem::damper::CollisionSetup;
using pdem::damper::Scene;

TEST(ObliqueWallImpact, SlidingThroughoutFollowsCoulombImpulseRelations) {
  // With v_t = 5 v_n the viscous force gamma_t sqrt(a) |v_t| exceeds mu F_n
  // during the whole contact, so F_t = -mu F_n at every step. Then the
  // tangential impulse is mu times the normal impulse: dv_t = -mu (1 + e_n) v_n
  // and dw = (R m / I) mu (1 + e_n) v_n. With the clamp on, F_n >= 0, and the
  // discrete scheme satisfies these relations to round-off.
  const Scene scene;
  CollisionSetup setup;
  setup.wall = true;
  setup.normal_speed = 1.0;
  setup.tangential_speed = 5.0;
  setup.steps_per_contact = 500;
  const auto r = pdem::damper::run_collision(scene, setup);
  const double radius = 0.5 * scene.grains.diameter;
  const double normal_impulse_per_mass = (1.0 + r.e_n) * setup.normal_speed;
  const double vt_out = r.vt_out + radius * r.w_out;  // centre's tangential velocity
  EXPECT_NEAR(vt_out, setup.tangential_speed - scene.contact.mu * normal_impulse_per_mass, 1e-10);
  EXPECT_NEAR(r.w_out, radius / (0.4 * radius * radius) * scene.contact.mu * normal_impulse_per_mass, 1e-7);
  EXPECT_GT(r.vt_out, 0.0);  // still sliding forward at the end
}

TEST(ObliqueWallImpact, StickingRegimeReachesRolling) {
  // A strong viscous tangential force (gamma_t = 1e5) below the Coulomb cap
  // brings the contact point to rest: the sphere leaves rolling, v = R w.
  // The law's torque arm is R, so I w + m R v_x is conserved exactly
  // (docs/physics.md, The contact law): rolling then gives v_x = (v_x0 + 0.4 R w0) / 1.4.
  Scene scene;
  scene.contact.gamma_t = 1e5;
  scene.contact.mu = 10.0;  // the cap never binds
  CollisionSetup setup;
  setup.wall = true;
  setup.normal_speed = 1.0;
  setup.tangential_speed = 0.3;
  setup.spin_1 = 20.0;
  setup.steps_per_contact = 1000;
  const auto r = pdem::damper::run_collision(scene, setup);
  const double radius = 0.5 * scene.grains.diameter;
  EXPECT_LT(std::fabs(r.vt_out), 1e-9 * std::fabs(r.vt_in));  // rolling: contact point at rest
  const double vx_rolling = (setup.tangential_speed + 0.4 * radius * setup.spin_1) / 1.4;
  EXPECT_NEAR(radius * r.w_out, vx_rolling, 1e-9);
  EXPECT_NEAR(r.e_t, 0.0, 1e-9);
}

TEST(ObliqueWallImpact, FrictionalDissipationIsKineticEnergyLostMinusCollisional) {
  Scene scene;
  for (const double vt : {0.2, 1.0, 5.0}) {
    CollisionSetup setup;
    setup.wall = true;
    setup.normal_speed = 1.0;
    setup.tangential_speed = vt;
    setup.spin_1 = -30.0;
    setup.steps_per_contact = 1000;
    const auto r = pdem::damper::run_collision(scene, setup);
    const double radius = 0.5 * scene.grains.diameter;
    const double m = scene.grains.mass, inertia = 0.4 * m * radius * radius;
    const double vx_out = r.vt_out + radius * r.w_out;
    const double vz_out = r.e_n * setup.normal_speed;
    const double e_out = 0.5 * m * (vx_out * vx_out + vz_out * vz_out) + 0.5 * inertia * r.w_out * r.w_out;
    const double lost = r.E_in - e_out;
    EXPECT_GT(r.E_fric, 0.0);
    // The mismatch is the ledger's residual, the integrator's error in the
    // elastic energy: O((dt/t_c)^2) of the energy in, about 1e-6 here.
    EXPECT_NEAR(r.E_fric, lost - r.E_coll, 2e-6 * r.E_in) << "vt " << vt;
  }
}

}  // namespace
