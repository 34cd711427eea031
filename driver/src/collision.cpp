// SPDX-License-Identifier: MIT
#include "collision.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <vector>
#include <sstream>

#include "pdem/error.hpp"
#include "pdem/hertz.hpp"
#include "pdem/system.hpp"
#include "wall_clock.hpp"

namespace pdem::damper {
namespace {

// Vertex of the parabola through three equally spaced samples: the peak of a
// smooth maximum, accurate to O(dt^3) instead of the O(dt^2) of the sample.
double parabolic_peak(double before, double at, double after) {
  const double curvature = before - 2.0 * at + after;
  if (!(curvature < 0.0)) return at;
  const double offset = 0.5 * (before - after) / curvature;
  return at - 0.25 * (before - after) * offset;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

CollisionResult run_collision(const Scene& scene, const CollisionSetup& setup) {
  if (!(setup.normal_speed > 0.0 && std::isfinite(setup.normal_speed)))
    throw pdem::Error(ErrorKind::invalid_argument, "normal impact speed --v0 must be finite and > 0");
  if (!std::isfinite(setup.tangential_speed) || !std::isfinite(setup.spin_1) || !std::isfinite(setup.spin_2))
    throw pdem::Error(ErrorKind::invalid_argument, "--vt, --w1 and --w2 must be finite");
  if (!(setup.steps_per_contact >= 10.0))
    throw pdem::Error(ErrorKind::invalid_argument, "--steps-per-contact must be >= 10");
  if (!(setup.start_phase >= 0.0 && setup.start_phase < 1.0))
    throw pdem::Error(ErrorKind::invalid_argument, "the collision's start phase must be in [0, 1)");

  const double radius = 0.5 * scene.grain_diameter();
  const double mass = scene.grain_mass();
  SystemConfig config = scene.system_config();
  // A box large enough that only the intended bodies touch, and no gravity.
  config.walls = pdem::box_wall_list({40.0 * radius, 40.0 * radius, 40.0 * radius});
  config.gravity = 0.0;
  // The impact itself must be allowed, whatever its speed.
  config.max_impact_speed = std::max(config.max_impact_speed, 2.0 * std::hypot(setup.normal_speed, setup.tangential_speed));
  System system(config);

  const double centre = 20.0 * radius;
  const double effective_mass = setup.wall ? mass : 0.5 * mass;
  const double contact_time = hertz_contact_time(effective_mass, config.contact.kn, setup.normal_speed);
  const double dt = scene.run.dt > 0.0 ? scene.run.dt : contact_time / setup.steps_per_contact;
  // The bodies start this far apart, so that the contact begins at t_start
  // (t = 0, exactly touching, when start_phase is 0).
  const double t_start = setup.start_phase * dt, gap = setup.normal_speed * t_start;
  ParticleState first;
  first.radius = radius;
  first.mass = mass;
  if (setup.wall) {
    first.position = {centre, centre, radius + gap};
    first.velocity = {setup.tangential_speed, 0.0, -setup.normal_speed};
  } else {
    first.position = {centre, centre, centre + radius + 0.5 * gap};
    first.velocity = {0.5 * setup.tangential_speed, 0.0, -0.5 * setup.normal_speed};
  }
  first.angular_velocity = {0.0, setup.spin_1, 0.0};
  system.add_particle(first);
  if (!setup.wall) {
    ParticleState second = first;
    second.position = {centre, centre, centre - radius - 0.5 * gap};
    second.velocity = {-0.5 * setup.tangential_speed, 0.0, 0.5 * setup.normal_speed};
    second.angular_velocity = {0.0, setup.spin_2, 0.0};
    system.add_particle(second);
  }

  // Normal overlap and the tangential velocity of the contact point (x), sphere 1 relative to the other body.
  auto overlap = [&] {
    const ParticleState a = system.particle(0);
    if (setup.wall) return radius - a.position.z;
    const ParticleState b = system.particle(1);
    const double dx = a.position.x - b.position.x, dy = a.position.y - b.position.y, dz = a.position.z - b.position.z;
    return 2.0 * radius - std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  // The normal: the line of centres (it turns slightly during an oblique
  // sphere-sphere contact; the outgoing velocities are resolved along the
  // normal at separation), and the tangent in the collision plane.
  auto relative_velocity = [&] {
    const ParticleState a = system.particle(0);
    return setup.wall ? a.velocity : a.velocity - system.particle(1).velocity;
  };
  double back_to_separation = 0.0;  // s: the line of centres is taken this long before now
  auto normal = [&] {
    if (setup.wall) return Vec3<double>{0.0, 0.0, 1.0};
    // Free flight after separation: the centres were back_to_separation * v_rel closer together.
    const Vec3<double> d = (system.particle(0).position - system.particle(1).position) -
                           back_to_separation * relative_velocity();
    return (1.0 / std::sqrt(dot(d, d))) * d;
  };
  auto normal_velocity = [&] { return dot(relative_velocity(), normal()); };  // positive when separating
  auto contact_point_velocity = [&] {  // along the tangent (n_z, 0, -n_x); spins about y
    const Vec3<double> n = normal();
    const double spins = system.particle(0).angular_velocity.y +
                         (setup.wall ? 0.0 : system.particle(1).angular_velocity.y);
    return dot(relative_velocity(), Vec3<double>{n.z, 0.0, -n.x}) - radius * spins;
  };

  CollisionResult r{};
  r.dt = dt;
  r.E_in = system.ledger().stored();
  r.vt_in = contact_point_velocity();

  // Sample the overlap each step; the collision is over once the overlap is
  // negative and the bodies separate (no force acts on them any more).
  double previous = 0.0, before_previous = 0.0, current = 0.0;
  double largest = 0.0;
  double t_end = std::numeric_limits<double>::quiet_NaN();
  // Counted in floating point first: a tiny run.dt gives more steps than an int64 holds.
  const double step_limit = 200.0 * contact_time / dt + 100.0;
  if (!(step_limit <= static_cast<double>(scene.run.max_steps))) {
    std::ostringstream s;
    s << "the collision may take " << step_limit << " time steps of " << dt << " s (200 contact times of "
      << contact_time << " s), more than run.max_steps = " << scene.run.max_steps << ": raise run.dt or run.max_steps";
    throw SceneError(s.str());
  }
  const auto max_steps = static_cast<std::int64_t>(step_limit);
  std::int64_t steps = 0;
  while (true) {
    system.step(dt);
    ++steps;
    before_previous = previous;
    previous = current;
    current = overlap();
    if (previous > largest && previous >= current && previous >= before_previous)
      largest = std::max(largest, parabolic_peak(before_previous, previous, current));
    if (current <= 0.0 && previous > 0.0 && normal_velocity() > 0.0) {
      // Linear interpolation of the zero crossing within the last step.
      t_end = system.time() - dt * (-current) / (previous - current);
      break;
    }
    if (steps % 4096 == 0) check_wall_time(scene.run.max_wall_time);
    if (steps > max_steps) {
      std::ostringstream s;
      s << "the bodies did not separate within " << max_steps << " steps (200 elastic contact times)";
      throw pdem::Error(ErrorKind::unstable, s.str());
    }
  }

  const EnergyLedger ledger = system.ledger();
  const ParticleState out = system.particle(0);
  back_to_separation = system.time() - t_end;
  r.e_n = normal_velocity() / setup.normal_speed;
  r.vt_out = contact_point_velocity();
  r.e_t = r.vt_in != 0.0 ? -r.vt_out / r.vt_in : std::numeric_limits<double>::quiet_NaN();
  r.w_out = out.angular_velocity.y;
  r.w2_out = setup.wall ? std::numeric_limits<double>::quiet_NaN() : system.particle(1).angular_velocity.y;
  r.t_contact = t_end - t_start;
  r.a_max = largest;
  r.E_coll = ledger.collision_grain + ledger.collision_wall;
  r.E_fric = ledger.friction_grain + ledger.friction_wall;
  r.ledger_residual = ledger.residual();
  r.steps = steps;
  return r;
}

namespace {

// The head-on collision of two grains at 1 m/s the advice and the accuracy
// search measure.
CollisionSetup head_on(double start_phase = 0.0) {
  CollisionSetup c;
  c.normal_speed = 1.0;
  c.start_phase = start_phase;
  return c;
}

// Its largest errors at time step dt over the advice_phases phases where the
// contact can begin: of e_n against reference_e_n, and of the ledger as a
// fraction of the energy. Also returns the collision that starts at phase 0.
struct PhaseErrors {
  double e_n_error = 0.0, residual_fraction = 0.0;
  CollisionResult at_phase_zero{};
};
// The scene for the advice's and the search's own collisions: at time step
// dt, and with the default step budget, since these short runs (at most
// 4000 steps a contact time) are pdem's work, not the user's run that
// run.max_steps bounds.
Scene collision_scene(const Scene& scene, double dt) {
  Scene s = scene;
  s.run.dt = dt;
  s.run.accuracy = 0.0;
  s.run.max_steps = Scene{}.run.max_steps;
  return s;
}

PhaseErrors phase_errors(const Scene& scene, double dt, double reference_e_n) {
  const Scene at_step = collision_scene(scene, dt);
  PhaseErrors errors;
  for (int k = 0; k < advice_phases; ++k) {
    const CollisionResult r = run_collision(at_step, head_on(static_cast<double>(k) / advice_phases));
    if (k == 0) errors.at_phase_zero = r;
    errors.e_n_error = std::max(errors.e_n_error, std::abs(r.e_n - reference_e_n));
    errors.residual_fraction = std::max(errors.residual_fraction, std::abs(r.ledger_residual) / r.E_in);
  }
  return errors;
}

double elastic_contact_time(const Scene& scene) {
  return hertz_contact_time(0.5 * scene.grain_mass(), scene.hertz_stiffness(), 1.0);
}

}  // namespace

double accuracy_time_step(const Scene& scene) {
  // A sweep asks once per case and point: the search is kept per contact law and accuracy.
  const std::vector<double> key{scene.grain_mass(), scene.grain_diameter(), scene.hertz_stiffness(),
                                scene.contact.gamma_n, scene.contact.gamma_t, scene.contact.mu,
                                static_cast<double>(scene.contact.clamp),
                                static_cast<double>(scene.contact.onset_correction),
                                static_cast<double>(scene.contact.torque_arm), scene.run.accuracy};
  static std::mutex guard;
  static std::map<std::vector<double>, double> found;
  {
    const std::lock_guard<std::mutex> lock(guard);
    if (const auto known = found.find(key); known != found.end()) return known->second;
  }
  const double contact_time = elastic_contact_time(scene);
  // The reference, within about 1e-6 of the exact restitution.
  const double reference_e_n = run_collision(collision_scene(scene, contact_time / 4000.0), head_on()).e_n;
  // From t_c / 1000 to t_c / 10 in steps of 5 %: the coarsest step whose
  // errors, and those of every finer step tried, stay within the accuracy
  // (the errors fall as dt^1.5 to dt^2.5, but not smoothly: the phases
  // sample where in a step the force switches on, and with the onset
  // correction the residual's parts of either sign can cancel).
  double chosen = 0.0, finest_error = 0.0;
  for (double per_contact = 1000.0; per_contact >= 10.0; per_contact /= 1.05) {
    const PhaseErrors e = phase_errors(scene, contact_time / per_contact, reference_e_n);
    const double error = std::max(e.e_n_error, e.residual_fraction);
    if (chosen == 0.0) finest_error = error;
    if (!(error <= scene.run.accuracy)) break;
    chosen = contact_time / per_contact;
  }
  if (!(chosen > 0.0)) {
    std::ostringstream s;
    s << "scene key run.accuracy = " << scene.run.accuracy << " is finer than the error of the finest step tried, t_c / "
      << "1000 (" << finest_error << " for these grains): raise run.accuracy or give run.dt";
    throw SceneError(s.str());
  }
  const std::lock_guard<std::mutex> lock(guard);
  found.emplace(key, chosen);
  return chosen;
}

TimeStepAdvice time_step_advice(const Scene& scene) {
  const double contact_time = elastic_contact_time(scene);
  // The damper's step for the grains: run.dt, from run.accuracy, or t_c / 25.
  const double dt = scene.run.dt > 0.0          ? scene.run.dt
                    : scene.run.accuracy > 0.0 ? accuracy_time_step(scene)
                                               : contact_time / 25.0;
  const double reference_e_n = run_collision(collision_scene(scene, dt / 16.0), head_on()).e_n;
  const PhaseErrors e = phase_errors(scene, dt, reference_e_n);
  return {dt, e.at_phase_zero.t_contact, e.at_phase_zero.e_n, e.e_n_error, e.residual_fraction};
}

nlohmann::json collision_json(const CollisionResult& r) {
  return {{"e_n", r.e_n},
          {"e_t", number_or_null(r.e_t)},
          {"vt_in", r.vt_in},
          {"vt_out", r.vt_out},
          {"w_out", r.w_out},
          {"w2_out", number_or_null(r.w2_out)},
          {"t_contact", r.t_contact},
          {"a_max", r.a_max},
          {"E_coll", r.E_coll},
          {"E_fric", r.E_fric},
          {"E_in", r.E_in},
          {"ledger_residual", r.ledger_residual},
          {"steps", r.steps},
          {"dt", r.dt}};
}

}  // namespace pdem::damper
