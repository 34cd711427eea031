// SPDX-License-Identifier: MIT
#include "damper.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "collision.hpp"
#include "linear_oscillator.hpp"
#include "portable_random.hpp"
#include "wall_clock.hpp"
#include "pdem/hertz.hpp"

namespace pdem::damper {
namespace {

// The time step of run.dt "auto": the one run.accuracy asks for, or else
// 1/25 of the elastic contact time of two grains at 1 m/s (0.85 us for the
// paper's grains); docs/scene.md says what each buys.
double automatic_time_step(const Scene& s) {
  if (s.grains.count == 0) return std::numeric_limits<double>::infinity();
  if (s.run.accuracy > 0.0) return accuracy_time_step(s);
  return hertz_contact_time(0.5 * s.grain_mass(), s.hertz_stiffness(), 1.0) / 25.0;
}

// The time step the drive at this period is run with: the largest whole
// fraction of the period (at least 20 steps) not above the target. N = 0: no
// contact sets the step; 20000 steps per period keep velocity Verlet's
// amplitude error near 1e-7.
double drive_steps_per_cycle(double period, double target) {
  if (!std::isfinite(target)) target = period / 20000.0;
  return std::max(20.0, std::ceil(period / target));
}

double target_time_step(const Scene& s) { return s.run.dt > 0 ? s.run.dt : automatic_time_step(s); }

}  // namespace

void check_settle_budget(const Scene& scene) {
  if (scene.grains.count == 0) return;
  const double target = target_time_step(scene), steps = std::ceil(scene.run.settle_max_time / target);
  if (!(steps <= static_cast<double>(scene.run.max_steps))) {  // NaN too
    std::ostringstream s;
    s.precision(3);
    s << "settling may take " << steps << " time steps of " << target << " s (run.settle_max_time = "
      << scene.run.settle_max_time << " s), more than run.max_steps = " << static_cast<double>(scene.run.max_steps)
      << ": raise run.max_steps or run.dt, or lower run.settle_max_time or the grains' stiffness and lightness";
    throw SceneError(s.str());
  }
}

void check_point_budget(const Scene& scene, double frequency) {
  if (!(frequency > 0.0 && frequency <= 10000.0)) throw SceneError("drive frequency must be in (0, 10000] Hz");
  const double period = 1.0 / frequency, target = target_time_step(scene);
  if (scene.run.dt > 0.0 && scene.run.dt > period / 200.0) {
    std::ostringstream s;
    s << "scene key run.dt = " << scene.run.dt << " s is coarser than 1/200 of the drive period (" << period
      << " s at " << frequency << " Hz), which it would not resolve: at most " << period / 200.0
      << " s, or \"auto\"";
    throw SceneError(s.str());
  }
  const double steps_per_cycle = drive_steps_per_cycle(period, target), dt = period / steps_per_cycle;
  if (scene.drive.mode == "spring") {
    // Velocity Verlet on the enclosure: resolved (and stable, which needs w dt < 2) with w dt and C dt / M below 0.05.
    const Scene::Enclosure& e = scene.enclosure;
    const double rate = std::max(std::sqrt(e.spring / e.mass), e.dashpot / e.mass);
    if (!(rate * dt <= 0.05)) {
      std::ostringstream s;
      s << "scene keys enclosure.mass = " << e.mass << " kg, enclosure.spring = " << e.spring
        << " N/m and enclosure.dashpot = " << e.dashpot << " N s/m give the enclosure a rate of " << rate
        << " 1/s, too fast for the time step " << dt << " s (rate times step " << rate * dt
        << ", at most 0.05): raise enclosure.mass or lower run.dt";
      throw SceneError(s.str());
    }
  }
  check_settle_budget(scene);
  const double settle_steps = scene.grains.count > 0 ? std::ceil(scene.run.settle_max_time / target) : 0.0;
  const double cycles = static_cast<double>(std::max(scene.run.max_cycles, 3 * scene.run.block_cycles));
  const double steps = settle_steps + cycles * steps_per_cycle;
  if (!(steps <= static_cast<double>(scene.run.max_steps))) {  // NaN too
    std::ostringstream s;
    s.precision(3);
    s << "the point at " << frequency << " Hz may take " << steps << " time steps of " << dt
      << " s (run.settle_max_time = " << scene.run.settle_max_time << " s, run.max_cycles = " << scene.run.max_cycles
      << "), more than run.max_steps = " << static_cast<double>(scene.run.max_steps)
      << ": raise run.max_steps, or lower run.max_cycles or the grains' stiffness (contact.kn) and lightness";
    throw SceneError(s.str());
  }
}

Damper::Damper(const Scene& scene, const GrainsState* start)
    : scene_(scene), system_(scene.system_config()), dt_target_(target_time_step(scene)) {
  dt_ = dt_target_;
  if (start != nullptr) {
    place_from(*start);
    return;
  }
  // A jittered lattice, just wider than a grain, filled layer by layer from
  // the floor; the last layer's sites in random order.
  const double d = scene_.grain_diameter();
  const double pitch = 1.002 * d;
  if (scene_.grains.count > 0 && scene_.enclosure.side / pitch > 1e4)
    throw SceneError("scene keys enclosure.side and grains.diameter: at most 10^4 grains across the enclosure (the "
                     "lattice the grains start on; got " + std::to_string(scene_.enclosure.side / pitch) + ")");
  const auto per_row = static_cast<std::int64_t>(scene_.enclosure.side / pitch);
  const std::int64_t per_layer = per_row * per_row;
  const std::int64_t count = scene_.grains.count;
  if (count > 0) {
    const std::int64_t layers = per_layer > 0 ? (count + per_layer - 1) / per_layer : 0;
    if (per_layer == 0 || static_cast<double>(layers) * pitch > scene_.enclosure.height) {
      std::ostringstream s;
      s << "scene key grains.count: " << count << " grains of diameter " << d << " m do not fit in the enclosure ("
        << per_layer << " per layer, " << static_cast<std::int64_t>(scene_.enclosure.height / pitch)
        << " layers at most)";
      throw SceneError(s.str());
    }
  }
  system_.set_floor(static_height(), 0.0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(scene_.grains.seed));
  auto unit = [&rng] { return uniform_real(rng, -1.0, 1.0); };  // the same on every platform
  const double margin = 0.5 * (scene_.enclosure.side - static_cast<double>(per_row) * pitch);
  const double play = 0.45 * (pitch - d);
  std::vector<std::int64_t> sites;
  for (std::int64_t k = 0; k < count; ++k) {
    const std::int64_t layer = k / per_layer;
    if (k % per_layer == 0) {  // the sites of this layer, shuffled
      sites.resize(per_layer);
      for (std::int64_t s = 0; s < per_layer; ++s) sites[s] = s;
      shuffle(sites, rng);
    }
    const std::int64_t site = sites[k % per_layer];
    ParticleState p;
    p.radius = 0.5 * d;
    p.mass = scene_.grain_mass();
    p.position = {margin + (static_cast<double>(site % per_row) + 0.5) * pitch + play * unit(),
                  margin + (static_cast<double>(site / per_row) + 0.5) * pitch + play * unit(),
                  system_.floor_height() + (static_cast<double>(layer) + 0.5) * pitch + play * unit()};
    p.velocity = {0.05 * unit(), 0.05 * unit(), 0.05 * unit()};
    system_.add_particle(p);
  }
  z_ = system_.floor_height();
}

void Damper::place_from(const GrainsState& start) {
  if (static_cast<std::int64_t>(start.grains.size()) != scene_.grains.count)
    throw SceneError("--state holds " + std::to_string(start.grains.size()) + " grains and scene key grains.count is " +
                     std::to_string(scene_.grains.count) + ": set grains.count to the state's");
  system_.set_floor(static_height(), 0.0);
  z_ = system_.floor_height();
  system_.reserve(start.grains.size());
  for (ParticleState g : start.grains) {
    g.position.z += z_ - start.floor;  // the same height above this floor
    system_.add_particle(g);
  }
  // The scene's time step was set for its own grains: a state of lighter or
  // smaller ones (a mass of 1e-300 kg) would need a far shorter one, and
  // settling at it would not end.
  if (!start.grains.empty() && !(dt_target_ <= system_.max_time_step())) {
    const auto lightest =
        std::min_element(start.grains.begin(), start.grains.end(),
                         [](const ParticleState& a, const ParticleState& b) { return a.mass < b.mass; });
    std::ostringstream s;
    s << "--state " << (start.source.empty() ? std::string("(in memory)") : start.source.substr(0, 200))
      << ": its grains' contact time allows a time step of at most " << system_.max_time_step()
      << " s, shorter than the scene's " << dt_target_ << " s (its lightest grain, "
      << (lightest - start.grains.begin()) << ", has a mass of " << lightest->mass << " kg against the scene's "
      << scene_.grain_mass() << " kg): give the scene the state was written with";
    throw SceneError(s.str());
  }
}

void Damper::resume_from(const GrainsState& state) {
  if (!std::isfinite(state.frequency))
    throw SceneError(
        "--continue: the state was not taken while driven (it has no pdem_frequency); give --state "
        "alone to settle its grains first");
  // The grains at the state's heights above its floor, the floor where it was.
  std::vector<double> xyz(3 * system_.size());
  system_.get_positions(xyz);
  for (std::size_t k = 2; k < xyz.size(); k += 3) xyz[k] += state.floor - z_;
  // Prescribed mode goes on with the enclosure at +A and at rest
  // (continue_drive), where every cycle ends: a state from mid-cycle would jump.
  if (prescribed() && std::abs(std::remainder(state.drive_phase, 2.0 * std::numbers::pi)) > 1e-6)
    throw SceneError("--continue: in prescribed mode the state must be taken at a whole drive cycle (pdem_drive_phase "
                     "0, as --write-state writes it; got " + std::to_string(state.drive_phase) + ")");
  z_ = state.floor, v_ = state.floor_velocity;
  system_.set_floor(z_, v_);
  system_.set_positions(xyz);
  drive_phase_ = state.drive_phase;  // continue_drive sets the frequency and keeps this phase
  update_wall_force();
}

GrainsState Damper::grains_state() {
  GrainsState s;
  s.floor = z_;
  s.floor_velocity = v_;
  s.time = time();
  if (frequency_ > 0.0) {
    s.frequency = frequency_;
    s.drive_phase = std::remainder(omega_ * time() + drive_phase_, 2.0 * std::numbers::pi);
  }
  s.box = {scene_.enclosure.side, scene_.enclosure.side, scene_.enclosure.height};
  s.grains.reserve(system_.size());
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system_.size()); ++id) s.grains.push_back(system_.particle(id));
  return s;
}

double Damper::grain_mass_total() const { return static_cast<double>(scene_.grains.count) * scene_.grain_mass(); }

double Damper::static_height() const {
  if (prescribed()) return scene_.drive.amplitude;
  // Spring rest at z - z_b = 0; under the weight of enclosure and grains, with the base at its mean position.
  return -(scene_.enclosure.mass + grain_mass_total()) * scene_.world.gravity / scene_.enclosure.spring;
}

double Damper::base_height() const { return scene_.drive.amplitude * std::cos(omega_ * time() + drive_phase_); }

double Damper::base_velocity() const {
  return -scene_.drive.amplitude * omega_ * std::sin(omega_ * time() + drive_phase_);
}

void Damper::update_wall_force() {
  double total = 0.0, onset = 0.0;
  for (const WallLoad& load : system_.wall_loads()) total += load.force.z, onset += load.onset_impulse.z;
  wall_force_on_grains_ = -total;
  wall_onset_impulse_on_grains_ = -onset;
}

SettleResult Damper::settle() {
  SettleResult r{false, 0.0, 0.0, 0.0, 0.0};
  const std::int64_t count = scene_.grains.count;
  if (count > 0) {
    const double dt = std::min(dt_target_, system_.max_time_step());
    const auto check_every = static_cast<std::int64_t>(std::ceil(1e-3 / dt));  // every millisecond
    const auto max_steps = static_cast<std::int64_t>(std::ceil(scene_.run.settle_max_time / dt));
    for (std::int64_t k = 1; k <= max_steps; ++k) {
      system_.step(dt, z_, 0.0);
      if (k % check_every == 0) {
        check_wall_time(scene_.run.max_wall_time);
        const EnergyLedger e = system_.ledger();
        r.kinetic_per_grain = (e.kinetic_translational + e.kinetic_rotational) / static_cast<double>(count);
        r.time = static_cast<double>(k) * dt;
        // Not before 50 ms: the grains start almost at rest and must fall first.
        if (r.time >= 0.05 && r.kinetic_per_grain < scene_.run.settle_energy) {
          r.settled = true;
          break;
        }
      }
    }
    const BedGeometry bed = bed_geometry();
    r.bed_height = bed.height;
    r.bed_surface = bed.surface;
  } else {
    r.settled = true;
  }
  return r;
}

void Damper::set_drive_frequency(double frequency) {
  if (!(frequency > 0.0 && std::isfinite(frequency)))
    throw SceneError("drive frequency must be finite and > 0 Hz");
  frequency_ = frequency;
  omega_ = 2.0 * std::numbers::pi * frequency;
  check_point_budget(scene_, frequency);
  const double period = 1.0 / frequency;
  steps_per_cycle_ = static_cast<std::int64_t>(drive_steps_per_cycle(period, dt_target_));
  dt_ = period / static_cast<double>(steps_per_cycle_);
  drive_steps_ = 0;
}

void Damper::take_baseline() {
  system_.reset_ledger();
  base_work_.reset();
  dashpot_.reset();
  baseline_stored_ = 0.0;
  baseline_stored_ = ledger().stored();
}

void Damper::continue_drive(double frequency) {
  // The phase at the end of the last cycle, w t + phi = phi modulo 2 pi.
  const double phase = drive_phase_;
  set_drive_frequency(frequency);
  drive_phase_ = phase;
  if (prescribed()) {
    z_ = scene_.drive.amplitude, v_ = 0.0, a_ = -scene_.drive.amplitude * omega_ * omega_;
    system_.set_floor(z_, v_);
  } else {
    start_suspension();  // the base velocity scales with the frequency; the suspension sees it
  }
  take_baseline();
}

void Damper::start_suspension() {
  const double M = scene_.enclosure.mass, K = scene_.enclosure.spring, C = scene_.enclosure.dashpot;
  relative_velocity_ = v_ - base_velocity();
  suspension_force_ = K * (z_ - base_height()) + C * relative_velocity_;
  a_ = (-suspension_force_ - M * scene_.world.gravity - wall_force_on_grains_) / M;
}

void Damper::start_drive(double frequency) {
  set_drive_frequency(frequency);
  const double amplitude = scene_.drive.amplitude;
  if (prescribed()) {
    drive_phase_ = 0.0;
    z_ = amplitude, v_ = 0.0, a_ = -amplitude * omega_ * omega_;
    system_.set_floor(z_, v_);
    update_wall_force();
  } else {
    // The enclosure starts on the linear steady state of M + m_p, the bed
    // carried with it: what is left of the transient is only the bed's own
    // response, not the free oscillation of the enclosure, whose decay time
    // 2M/C (0.62 s) would otherwise beat with the drive for many cycles.
    // The drive's phase is chosen so that this state passes the static
    // equilibrium, where the settled bed is, at t = 0: only the velocities
    // change, at -w |Z| (Z the steady response).
    const std::complex<double> response = steady_response(
        {scene_.enclosure.mass + grain_mass_total(), scene_.enclosure.spring, scene_.enclosure.dashpot, amplitude,
         omega_, scene_.world.gravity});
    drive_phase_ = 0.5 * std::numbers::pi - std::arg(response);
    carry_bed(-omega_ * std::abs(response));
    update_wall_force();
    start_suspension();
  }
  take_baseline();
}

BedGeometry Damper::bed_geometry() {
  const auto count = static_cast<std::int32_t>(system_.size());
  if (count == 0) return {0.0, 0.0};
  double top = 0.0, centres = 0.0;
  for (std::int32_t id = 0; id < count; ++id) {
    const ParticleState p = system_.particle(id);
    top = std::max(top, p.position.z + p.radius - z_);
    centres += p.position.z - z_;
  }
  return {top, 2.0 * centres / static_cast<double>(count)};
}

void Damper::start_drive(double frequency, const LumpedStart& lumped) {
  if (prescribed()) throw std::logic_error("pdem: a lumped start is for spring mode");
  set_drive_frequency(frequency);
  drive_phase_ = 0.0;
  const double headroom = scene_.enclosure.height - bed_geometry().height - 0.1 * scene_.grain_diameter();
  const double lift = std::clamp(lumped.lift, 0.0, std::max(headroom, 0.0));
  // The box moves first: each grain is checked against the walls as it is
  // set, and lands inside the moved box.
  const double shift = lumped.z - z_ + lift, carried = lumped.bed_velocity - v_;
  z_ = lumped.z, v_ = lumped.v;
  system_.set_floor(z_, v_);
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system_.size()); ++id) {
    ParticleState p = system_.particle(id);
    p.position.z += shift;
    p.velocity.z += carried;
    system_.set_particle(id, p);
  }
  update_wall_force();
  start_suspension();
  take_baseline();
}

void Damper::carry_bed(double velocity) {
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(system_.size()); ++id) {
    ParticleState p = system_.particle(id);
    p.velocity.z += velocity - v_;
    system_.set_particle(id, p);
  }
  system_.set_floor(z_, velocity);
  v_ = velocity;
}

void Damper::step() {
  drive_step();
  if (observer_) {
    const std::int64_t every = observe_every_ > 0 ? observe_every_ : std::max<std::int64_t>(1, steps_per_cycle_ / 20);
    if ((drive_steps_ - observe_start_) % every == 0) observer_(*this);
  }
}

void Damper::observe_steps(std::function<void(Damper&)> observer, std::int64_t every) {
  observer_ = std::move(observer);
  observe_every_ = every;
  observe_start_ = drive_steps_;
}

void Damper::drive_step() {
  const double t_end = static_cast<double>(drive_steps_ + 1) * dt_;
  const double amplitude = scene_.drive.amplitude;
  if (prescribed()) {
    const double z_end = amplitude * std::cos(omega_ * t_end + drive_phase_);
    const double v_end = -amplitude * omega_ * std::sin(omega_ * t_end + drive_phase_);
    system_.step(dt_, z_end, v_end);
    z_ = z_end, v_ = v_end, a_ = -omega_ * omega_ * z_end;
    ++drive_steps_;
    update_wall_force();
    return;
  }
  // Velocity Verlet for the enclosure, like the grains: the floor moves to
  // z(t+dt) and the forces there are evaluated with the predicted velocity
  // v(t) + dt a(t); then v(t+dt) = v(t) + dt/2 (a(t) + a(t+dt)).
  const double M = scene_.enclosure.mass, K = scene_.enclosure.spring, C = scene_.enclosure.dashpot;
  const double displacement = dt_ * v_ + 0.5 * dt_ * dt_ * a_;
  const double z_end = z_ + displacement;
  const double v_predicted = v_ + dt_ * a_;
  system_.step(dt_, z_end, v_predicted);
  ++drive_steps_;
  update_wall_force();
  const double base_start = amplitude * std::cos(omega_ * (t_end - dt_) + drive_phase_);
  const double base_end = amplitude * std::cos(omega_ * t_end + drive_phase_);
  const double base_velocity_end = -amplitude * omega_ * std::sin(omega_ * t_end + drive_phase_);
  const double relative_velocity = v_predicted - base_velocity_end;
  const double suspension = K * (z_end - base_end) + C * relative_velocity;
  // The grains push the enclosure with minus the force the walls exert on them.
  const double a_end = (-suspension - M * scene_.world.gravity - wall_force_on_grains_) / M;
  // Ledger: each force's trapezoid along the step's displacement, as in the
  // kernel (System::book_transfers). The spring energy is a state function.
  const double base_displacement = base_end - base_start;
  base_work_.add(-0.5 * (suspension_force_ + suspension) * base_displacement);
  dashpot_.add(0.5 * C * (relative_velocity_ + relative_velocity) * (displacement - base_displacement));
  suspension_force_ = suspension;
  relative_velocity_ = relative_velocity;
  // The onset impulses of the walls' young contacts: the enclosure gets the
  // opposite of the grains'.
  v_ += 0.5 * dt_ * (a_ + a_end) - wall_onset_impulse_on_grains_ / M;
  z_ = z_end;
  a_ = a_end;
}

DamperLedger Damper::ledger() {
  DamperLedger d;
  d.grains = system_.ledger();
  if (prescribed()) {
    d.base_work = d.grains.wall_work;
  } else {
    const double M = scene_.enclosure.mass;
    const double stretch = z_ - base_height();
    d.enclosure_kinetic = 0.5 * M * v_ * v_;
    d.enclosure_gravitational = M * scene_.world.gravity * z_;
    d.spring = 0.5 * scene_.enclosure.spring * stretch * stretch;
    d.base_work = base_work_.value();
    d.dashpot = dashpot_.value();
  }
  d.baseline_stored = baseline_stored_;
  return d;
}

}  // namespace pdem::damper
