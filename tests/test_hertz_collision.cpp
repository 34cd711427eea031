// SPDX-License-Identifier: MIT
// Elastic Hertz collisions against the closed forms of docs/physics.md, The contact law.
#include <gtest/gtest.h>

#include "collision.hpp"
#include "pdem/hertz.hpp"

namespace {

using pdem::damper::CollisionSetup;
using pdem::damper::Scene;

Scene elastic_scene() {
  Scene s;
  s.contact.gamma_n = 0.0;
  s.contact.gamma_t = 0.0;
  return s;
}

// The closed forms are exact for gamma = 0; at 200 steps per contact the
// velocity-Verlet error in duration and peak overlap is O((dt/t_c)^2), far
// below the 0.3 % the issue allows.
void expect_matches_closed_form(bool wall, double speed) {
  const Scene scene = elastic_scene();
  CollisionSetup setup;
  setup.wall = wall;
  setup.normal_speed = speed;
  setup.steps_per_contact = 200;
  const auto r = pdem::damper::run_collision(scene, setup);
  const double m_eff = wall ? scene.grains.mass : 0.5 * scene.grains.mass;
  const double t_c = pdem::hertz_contact_time(m_eff, scene.contact.kn, speed);
  const double a_max = pdem::hertz_max_overlap(m_eff, scene.contact.kn, speed);
  EXPECT_NEAR(r.t_contact / t_c, 1.0, 3e-3) << "speed " << speed;
  EXPECT_NEAR(r.a_max / a_max, 1.0, 3e-3) << "speed " << speed;
  EXPECT_NEAR(r.e_n, 1.0, 1e-6);
}

TEST(ElasticHertzCollision, SphereSphereDurationAndOverlapMatchClosedForm) {
  for (double v : {0.01, 0.1, 1.0, 5.0}) expect_matches_closed_form(false, v);
}

TEST(ElasticHertzCollision, SphereWallDurationAndOverlapMatchClosedForm) {
  for (double v : {0.01, 0.1, 1.0, 5.0}) expect_matches_closed_form(true, v);
}

TEST(ElasticHertzCollision, PaperValuesQuotedInPhysicsNotes) {
  // The physics reference: two grains at 1 m/s, t_c = 21 us and a_max = 7.2 um; a grain on a wall, 28 us.
  const Scene scene = elastic_scene();
  EXPECT_NEAR(pdem::hertz_contact_time(0.5 * scene.grains.mass, scene.contact.kn, 1.0), 21e-6, 0.5e-6);
  EXPECT_NEAR(pdem::hertz_max_overlap(0.5 * scene.grains.mass, scene.contact.kn, 1.0), 7.2e-6, 0.1e-6);
  EXPECT_NEAR(pdem::hertz_contact_time(scene.grains.mass, scene.contact.kn, 1.0), 28e-6, 0.5e-6);
}

}  // namespace
