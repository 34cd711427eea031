#include "collision.hpp"

#include <cmath>
#include <limits>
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
  config.box = {40.0 * radius, 40.0 * radius, 40.0 * radius};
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

TimeStepAdvice time_step_advice(const Scene& scene) {
  CollisionSetup head_on;
  head_on.normal_speed = 1.0;
  head_on.steps_per_contact = 25.0;  // the damper's automatic step when run.dt is "auto"
  const CollisionResult at_step = run_collision(scene, head_on);
  Scene fine = scene;
  fine.run.dt = at_step.dt / 16.0;
  const CollisionResult reference = run_collision(fine, head_on);
  TimeStepAdvice advice{at_step.dt, at_step.t_contact, at_step.e_n, 0.0, 0.0};
  for (int k = 0; k < advice_phases; ++k) {
    head_on.start_phase = static_cast<double>(k) / advice_phases;
    const CollisionResult r = k == 0 ? at_step : run_collision(scene, head_on);
    advice.e_n_error = std::max(advice.e_n_error, std::abs(r.e_n - reference.e_n));
    advice.residual_fraction = std::max(advice.residual_fraction, std::abs(r.ledger_residual) / r.E_in);
  }
  return advice;
}

}  // namespace pdem::damper
