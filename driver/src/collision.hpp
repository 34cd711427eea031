// SPDX-License-Identifier: MIT
#pragma once
// One two-body collision (`pdem collide`): two equal spheres in their centre-
// of-mass frame, or one sphere on the fixed floor, without gravity, run until
// the bodies separate. The normal is along z, the tangential velocity along x,
// spins about y.

#include <cstdint>
#include <nlohmann/json.hpp>

#include "scene.hpp"

namespace pdem::damper {

struct CollisionSetup {
  bool wall = false;          // sphere on the fixed floor instead of two spheres
  double normal_speed = 1.0;  // approach speed along the normal, m/s (> 0)
  double tangential_speed = 0.0;  // relative tangential velocity of the centres, m/s
  double spin_1 = 0.0;        // angular velocity of sphere 1 about y, rad/s
  double spin_2 = 0.0;        // angular velocity of sphere 2 about y, rad/s (sphere-sphere only)
  // Time step as a fraction of the elastic Hertz contact time (used when the
  // scene's run.dt is "auto").
  double steps_per_contact = 10000.0;
  // Where within a time step the contact begins, as a fraction in [0, 1):
  // the bodies start normal_speed * start_phase * dt apart. In a bed, contacts
  // begin at any phase, and the error of the step where the force switches on
  // depends on it.
  double start_phase = 0.0;
};

struct CollisionResult {
  double e_n;           // normal restitution: outgoing / incoming normal relative speed
  double e_t;           // tangential restitution, -(v_t,out / v_t,in) of the contact point (NaN if v_t,in = 0)
  double vt_in, vt_out; // tangential velocity of the contact point (sphere 1 relative to 2 or to the wall), m/s
  double w_out;         // spin of sphere 1 about y after the collision, rad/s
  double w2_out;        // spin of sphere 2 about y after the collision, rad/s (NaN for a wall)
  double t_contact;     // time with positive overlap, s (from the contact's start)
  double a_max;         // largest overlap, m
  double E_coll, E_fric;  // dissipated, J
  double E_in;          // kinetic energy before, J
  double ledger_residual;  // J
  std::int64_t steps;
  double dt;
};

CollisionResult run_collision(const Scene& scene, const CollisionSetup& setup);

// The result as `pdem collide --json` prints it (e_t and w2_out null where undefined).
nlohmann::json collision_json(const CollisionResult& result);

struct TimeStepAdvice {
  double dt;                 // s, the scene's step for the grains
  double contact_time;       // s, the collision's
  double e_n;                // its normal restitution at dt
  double e_n_error;          // the largest |e_n(dt) - e_n(dt / 16)| over the phases
  double residual_fraction;  // the largest |ledger residual| / kinetic energy in, at dt, over the phases
};

// The time-step advice a damper run prints first (DESIGN.md): a head-on
// collision of two of the scene's grains at 1 m/s with its contact law, run
// at the scene's time step (run.dt, from run.accuracy, or t_c / 25) starting at
// advice_phases phases within the step, against one at 1/16 of the step;
// the largest errors over the phases, measured now rather than read from a table.
inline constexpr int advice_phases = 8;
TimeStepAdvice time_step_advice(const Scene& scene);

// The time step run.accuracy asks for: the coarsest of t_c / 1000 to t_c / 10
// (5 % apart) at which a head-on collision of two grains at 1 m/s, started at
// each of advice_phases phases, stays within run.accuracy in restitution and
// in its ledger residual over its energy, as does every finer step tried;
// against the same collision at t_c / 4000. t_c: the elastic contact time of
// that collision. Throws SceneError where even t_c / 1000 misses it.
double accuracy_time_step(const Scene& scene);

}  // namespace pdem::damper
