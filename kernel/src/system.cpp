// SPDX-License-Identifier: MIT
#include "pdem/system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "pdem/error.hpp"
#include "pdem/hertz.hpp"
#include "pdem/threads.hpp"
#include "step_kernels.hpp"
#include "system_storage.hpp"
#include "threading.hpp"
#include "validation.hpp"

namespace pdem {
namespace {

// A grain's distance in front of a wall (the pass's expression).
double wall_distance(const WallNow& wall, const ParticleArrays& p, std::size_t i) {
  return wall.normal[0] * p.x[i] + wall.normal[1] * p.y[i] + wall.normal[2] * p.z[i] - wall.offset;
}

// The library reports every failure as a pdem::Error, so that a host needs
// one catch: a failed allocation (std::bad_alloc, or std::length_error from
// a container) becomes ErrorKind::out_of_memory.
template <class Call>
auto reporting_allocation_failures(const char* what, Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const std::bad_alloc&) {
    throw Error(ErrorKind::out_of_memory, std::string("out of memory in ") + what);
  } catch (const std::length_error&) {
    throw Error(ErrorKind::out_of_memory, std::string("out of memory in ") + what);
  }
}

}  // namespace

System::StoragePointer::StoragePointer() : storage_(std::make_unique<Storage>()) {}
System::StoragePointer::StoragePointer(const StoragePointer& other)
    : storage_(std::make_unique<Storage>(*other.storage_)) {}
System::StoragePointer& System::StoragePointer::operator=(const StoragePointer& other) {
  if (this != &other) storage_ = std::make_unique<Storage>(*other.storage_);
  return *this;
}
System::StoragePointer::StoragePointer(StoragePointer&&) noexcept = default;
System::StoragePointer& System::StoragePointer::operator=(StoragePointer&&) noexcept = default;
System::StoragePointer::~StoragePointer() = default;

System::System(const SystemConfig& config) : config_(config) {
  validate_config(config_);
  validate_boundaries(config_);
  for (WallPlane& wall : config_.walls) {
    // Divided, not multiplied by the inverse: a normal along an axis then
    // stays exactly +-1 there, and takes the vector pass's axis path.
    const double length = std::sqrt(dot(wall.normal, wall.normal));
    wall.normal = {wall.normal.x / length, wall.normal.y / length, wall.normal.z / length};
  }
  for (int k = 0; k < 3; ++k) {
    const PeriodicAxis& axis = config_.periodic[k];
    storage_->periods.length[k] = axis.periodic() ? axis.length : 0.0;
    storage_->periods.inverse_length[k] = axis.periodic() ? 1.0 / axis.length : 0.0;
    storage_->periods.any = storage_->periods.any || axis.periodic();
  }
  place_walls();
  instruction_set_ = config_.instruction_set == InstructionSet::automatic ? detect_instruction_set()
                                                                          : config_.instruction_set;
  pass_ = select_step_pass(config_.contact, config_.ledger, config_.specialize, instruction_set_);
  threads_ = config_.threads > 0 ? config_.threads : std::min(processors(), max_kernel_threads);
}

std::size_t System::size() const { return storage_->particles.size(); }
std::size_t System::neighbor_list_builds() const { return storage_->neighbors.builds(); }
std::size_t System::neighbor_list_entries() const { return storage_->neighbors.pair_count(); }
std::size_t System::neighbor_list_stored_entries() const { return storage_->neighbors.stored_entries(); }

std::int32_t System::add_particle(const ParticleState& state) {
  validate_particle(state, config_, storage_->walls_now.data());
  if (storage_->particles.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(ErrorKind::invalid_argument, "too many particles: at most 2^31 - 1");
  return append_particle(state);
}

std::int32_t System::append_particle(const ParticleState& state) {
  const std::size_t slot = storage_->particles.size();
  const auto id = static_cast<std::int32_t>(slot);
  reporting_allocation_failures("add_particle", [&] {
    try {  // both grow, or neither (shrinking back never allocates)
      if (slot_of_id_.size() == slot_of_id_.capacity()) slot_of_id_.reserve(2 * slot + 8);
      storage_->particles.resize(slot + 1);
    } catch (...) {
      storage_->particles.resize(slot);
      throw;
    }
  });
  storage_->particles.id[slot] = id;
  slot_of_id_.push_back(id);
  write_particle(slot, state);
  max_radius_ = std::max(max_radius_, state.radius);
  min_mass_ = slot == 0 ? state.mass : std::min(min_mass_, state.mass);
  update_limits();
  return id;
}

void System::reserve(std::size_t count) {
  if (count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(ErrorKind::invalid_argument, "reserve: at most 2^31 - 1 particles (got " + std::to_string(count) + ")");
  reporting_allocation_failures("reserve", [&] {
    storage_->particles.reserve(count);
    slot_of_id_.reserve(count);
  });
}

std::int32_t System::slot_of(std::int32_t id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= slot_of_id_.size()) {
    std::ostringstream s;
    s << "particle id must be in [0, " << slot_of_id_.size() << ") (got " << id << ")";
    throw Error(ErrorKind::invalid_argument, s.str());
  }
  return slot_of_id_[id];
}

ParticleState System::particle(std::int32_t id) const {
  const std::int32_t s = slot_of(id);
  const ParticleArrays& p = storage_->particles;
  ParticleState state;
  state.position = {p.x[s], p.y[s], p.z[s]};
  state.velocity = {p.vx[s], p.vy[s], p.vz[s]};
  state.angular_velocity = {p.wx[s], p.wy[s], p.wz[s]};
  state.radius = p.radius[s];
  state.mass = p.mass[s];
  state.inertia = 1.0 / p.inv_inertia[s];
  return state;
}

void System::set_particle(std::int32_t id, const ParticleState& state) {
  const std::int32_t s = slot_of(id);
  validate_particle(state, config_, storage_->walls_now.data());
  const double old_radius = storage_->particles.radius[s], old_mass = storage_->particles.mass[s];
  write_particle(static_cast<std::size_t>(s), state);
  // The extremes set the cell size, the skin and the time-step limit. Only
  // where this grain held one and gave it up are all grains scanned again:
  // a host that sets every grain in turn then pays O(N), not O(N^2).
  if ((old_radius == max_radius_ && state.radius < old_radius) || (old_mass == min_mass_ && state.mass > old_mass))
    update_extremes();
  max_radius_ = std::max(max_radius_, state.radius);
  min_mass_ = std::min(min_mass_, state.mass);
  update_limits();
}

void System::update_extremes() {
  const ParticleArrays& p = storage_->particles;
  max_radius_ = 0.0;
  min_mass_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    max_radius_ = std::max(max_radius_, p.radius[i]);
    min_mass_ = std::min(min_mass_, p.mass[i]);
  }
}

void System::update_limits() {
  skin_ = config_.skin_fraction * 2.0 * max_radius_;
  accepted_dt_ = std::numeric_limits<double>::quiet_NaN();
  forces_current_ = false;
  neighbors_current_ = false;
}

void System::write_particle(std::size_t s, const ParticleState& state) {
  ParticleArrays& p = storage_->particles;
  p.x[s] = state.position.x, p.y[s] = state.position.y, p.z[s] = state.position.z;
  p.vx[s] = state.velocity.x, p.vy[s] = state.velocity.y, p.vz[s] = state.velocity.z;
  p.wx[s] = state.angular_velocity.x, p.wy[s] = state.angular_velocity.y, p.wz[s] = state.angular_velocity.z;
  p.radius[s] = state.radius;
  p.mass[s] = state.mass;
  p.inv_mass[s] = 1.0 / state.mass;
  const double inertia = state.inertia > 0.0 ? state.inertia : 0.4 * state.mass * state.radius * state.radius;
  p.inv_inertia[s] = 1.0 / inertia;
}

void System::set_wall_frame(const WallFrame& frame) {
  validate_frame("wall frame", frame);
  frame_ = frame;
  place_walls();
  forces_current_ = false;  // the walls moved; the list holds pairs only and stays
}

void System::set_floor(double height, double velocity) {
  WallFrame frame = frame_;
  frame.displacement.z = height, frame.velocity.z = velocity;
  set_wall_frame(frame);
}

void System::place_walls() {
  walls_checked_ = false;  // the grains are checked against the walls where they are now, when next needed
  for (std::size_t w = 0; w < config_.walls.size(); ++w) {
    const WallPlane& wall = config_.walls[w];
    const Vec3<double> point = wall.point + time_ * wall.velocity + frame_.displacement;
    const Vec3<double> velocity = wall.velocity + frame_.velocity;
    const double n[3] = {wall.normal.x, wall.normal.y, wall.normal.z};
    int axis = -1;
    for (int k = 0; k < 3; ++k)
      if (std::fabs(n[k]) == 1.0 && n[(k + 1) % 3] == 0.0 && n[(k + 2) % 3] == 0.0) axis = k;
    storage_->walls_now[w] = {{n[0], n[1], n[2]}, dot(wall.normal, point), {velocity.x, velocity.y, velocity.z}, axis};
  }
}

double System::max_time_step() const {
  if (storage_->particles.size() == 0) return std::numeric_limits<double>::infinity();
  // The lightest pair of grains: effective mass m_min / 2 (a wall contact has m_min).
  return hertz_contact_time(0.5 * min_mass_, config_.contact.kn, config_.max_impact_speed);
}

void System::check_time_step(double dt) {
  if (dt == accepted_dt_) return;
  const double limit = max_time_step();
  if (!(std::isfinite(dt) && dt > 0.0 && dt <= limit)) {
    std::ostringstream s;
    s.precision(6);
    s << "time step dt must be finite and in (0, " << limit
      << "] s, the elastic contact time of the lightest pair at max_impact_speed = " << config_.max_impact_speed
      << " m/s (got " << dt << ")";
    throw Error(ErrorKind::invalid_argument, s.str());
  }
  accepted_dt_ = dt;
}

void System::fail(const std::string& message, ErrorKind kind) {
  std::ostringstream s;
  s.precision(10);
  s << "step " << steps_ << " (t = " << time_ << " s): " << message;
  failed_ = true;
  failure_ = s.str();
  failure_kind_ = kind;
  throw Error(kind, failure_);
}

void System::rebuild_neighbors() {
  const auto start = std::chrono::steady_clock::now();
  storage_->neighbors.build(storage_->particles, config_.periodic, skin_, config_.max_overlap_fraction);
  list_build_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  drift_shift_ = {0.0, 0.0, 0.0};
  predicted_dt_ = std::numeric_limits<double>::quiet_NaN();  // the criterion is measured from the new build
  for (std::size_t s = 0; s < storage_->particles.size(); ++s)
    slot_of_id_[storage_->particles.id[s]] = static_cast<std::int32_t>(s);
  neighbors_current_ = true;
}

void System::refresh_forces() {
  if (forces_current_) return;
  if (failed_) throw Error(failure_kind_, failure_);
  if (!walls_checked_) check_inside_walls();
  if (!neighbors_current_) {
    try {
      reporting_allocation_failures("the neighbour list's build", [&] { rebuild_neighbors(); });
    } catch (const Error& e) {
      // Grains placed into each other are refused before the build reorders
      // anything (invalid_argument): the host may move them apart. Any other
      // failure stopped the build half-way: the grains' order is not a list's.
      if (e.kind() == ErrorKind::invalid_argument)
        throw Error(e.kind(), std::string("the grains were placed overlapping, or at the same position: ") + e.what());
      failed_ = true;
      failure_ = e.what();
      failure_kind_ = e.kind();
      throw;
    }
  }
  PassReport report;
  run_pass(std::isfinite(accepted_dt_) ? accepted_dt_ : 0.0, false, false, report);
  // Grains placed (add_particle, set_particle) too deep in each other, or at
  // one position, where their normal is 0/0 and the forces NaN.
  const char* placed = "the grains were placed overlapping, or at the same position";
  // The host's placement is at fault, not a step: invalid_argument.
  if (latest_.overlap_limit_slot >= 0)
    report_deep_overlap(latest_.overlap_limit_slot, placed, ErrorKind::invalid_argument);
  const ParticleArrays& p = storage_->particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.fx[i] + p.fy[i] + p.fz[i]))
      report_deep_overlap(static_cast<std::int32_t>(i), placed, ErrorKind::invalid_argument);
  pending_ = {report.sums.velocity, report.sums.acceleration};
  forces_current_ = true;
  forces_saw_predicted_velocities_ = false;
  if (baseline_pending_) reset_ledger();
}

void System::run_pass(double dt, bool drift, bool kick, PassReport& report) {
  // The team is tried when the grains first need it, after the host's own
  // allocations, so that a team the runtime could not start never runs.
  if (!team_checked_ && threads_ > 1 &&
      storage_->particles.size() >= 2 * static_cast<std::size_t>(grains_per_thread_minimum)) {
    threads_ = startable_threads(threads_);
    team_checked_ = true;
  }
  const KernelInput input{config_.contact,
                          max_radius_,
                          config_.max_overlap_fraction,
                          storage_->walls_now.data(),
                          static_cast<int>(config_.walls.size()),
                          storage_->periods,
                          config_.gravity,
                          dt,
                          drift,
                          kick,
                          drift_shift_,
                          threads_};
  pass_(input, storage_->neighbors, storage_->particles, latest_, report);
  law_counts_.evaluations += latest_.law.evaluations;
  law_counts_.contacts += latest_.law.contacts;
  next_displacement_squared_ = report.next_displacement_squared;
  drift_shift_ = report.next_shift;
  predicted_dt_ = dt;
}

System::DriftBound System::drift_bound(double dt, bool from_build) const {
  // The list criterion (step_kernels.hpp) for a drift by dt from the current
  // state, measured from the list's build or from where the grains are now,
  // with the midpoint of the displacements' range as the common translation.
  const ParticleArrays& p = storage_->particles;
  const std::size_t n = p.size();
  if (dt == 0.0 && from_build) return displacement_bound_since_build();
  auto displacement = [&](std::size_t i) {
    const double ax = p.fx[i] * p.inv_mass[i], ay = p.fy[i] * p.inv_mass[i];
    const double az = p.fz[i] * p.inv_mass[i] - config_.gravity;
    return Vec3<double>{
        drifted(p.x[i], p.vx[i], ax, dt) - (from_build ? storage_->neighbors.reference_x()[i] : p.x[i]),
        drifted(p.y[i], p.vy[i], ay, dt) - (from_build ? storage_->neighbors.reference_y()[i] : p.y[i]),
        drifted(p.z[i], p.vz[i], az, dt) - (from_build ? storage_->neighbors.reference_z()[i] : p.z[i])};
  };
  double low[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, high[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<double> d = displacement(i);
    const double axes[3] = {d.x, d.y, d.z};
    for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], axes[k]), high[k] = std::max(high[k], axes[k]);
  }
  DriftBound bound{0.0, midrange(low, high)};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<double> e = displacement(i) - bound.shift;
    const double e2 = dot(e, e);
    if (!(e2 <= bound.largest_squared)) bound.largest_squared = e2;  // a NaN stays: the list does not hold
  }
  return bound;
}

System::DriftBound System::displacement_bound_since_build() const {
  // drift_bound for dt = 0 from the build, where a drift is no drift: the
  // displacements x - x_build alone, without the forces' and velocities'
  // reads. A non-finite coordinate makes the sum NaN, and the bound with it
  // (std::min and std::max would pass over a NaN).
  const ParticleArrays& p = storage_->particles;
  const double *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
  const double *bx = storage_->neighbors.reference_x(), *by = storage_->neighbors.reference_y(),
               *bz = storage_->neighbors.reference_z();
  const std::size_t n = p.size();
  double lx = HUGE_VAL, ly = HUGE_VAL, lz = HUGE_VAL, hx = -HUGE_VAL, hy = -HUGE_VAL, hz = -HUGE_VAL, sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - bx[i], dy = y[i] - by[i], dz = z[i] - bz[i];
    lx = std::min(lx, dx), ly = std::min(ly, dy), lz = std::min(lz, dz);
    hx = std::max(hx, dx), hy = std::max(hy, dy), hz = std::max(hz, dz);
    sum += dx + dy + dz;
  }
  const double low[3] = {lx, ly, lz}, high[3] = {hx, hy, hz};
  DriftBound bound{0.0, midrange(low, high)};
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ex = x[i] - bx[i] - bound.shift.x, ey = y[i] - by[i] - bound.shift.y,
                 ez = z[i] - bz[i] - bound.shift.z;
    largest = std::max(largest, ex * ex + ey * ey + ez * ez);
  }
  bound.largest_squared = std::isfinite(sum) ? largest : std::nan("");
  return bound;
}

bool System::holds_for_skin(double displacement_squared) const {
  // The margin covers any difference in rounding between prediction and drift.
  return displacement_squared <= (1.0 - 1e-9) * 0.25 * skin_ * skin_;
}

bool System::list_holds_after_drift(double dt) {
  if (predicted_dt_ != dt) {
    const DriftBound bound = drift_bound(dt, true);
    next_displacement_squared_ = bound.largest_squared;
    drift_shift_ = bound.shift;
    predicted_dt_ = dt;
  }
  return holds_for_skin(next_displacement_squared_);
}

void System::check_inside_walls() {
  const std::int64_t slot =
      first_outside(storage_->walls_now.data(), static_cast<int>(config_.walls.size()), storage_->particles);
  if (slot >= 0) report_outside(slot);
}

void System::report_outside(std::int64_t slot) {
  const ParticleArrays& p = storage_->particles;
  std::ostringstream s;
  s.precision(10);
  s << "grain " << p.id[slot] << " is behind a wall (or not finite) at (" << p.x[slot] << ", " << p.y[slot] << ", "
    << p.z[slot] << ") m with the walls' frame at (" << frame_.displacement.x << ", " << frame_.displacement.y
    << ", " << frame_.displacement.z
    << ") m; the time step is too large for the impact speeds or the walls moved too fast";
  fail(s.str());
}

void System::book_transfers(double dt, const ChannelSums& sums, const ForceEvaluation& start,
                            const Vec3<double>& frame_start) {
  // The work of each channel on the grains over the step (step_kernels.hpp):
  // the trapezoid (F(t) + F(t+dt))/2 . dx, dx = dt (v(t) + dt/2 a(t)), whose
  // F(t) half was prepared at the end of the previous step as F . v and F . a.
  const double half_dt = 0.5 * dt;
  auto channel = [&](double ChannelWork::*c) {
    return half_dt * (sums.back.*c + pending_.velocity.*c + half_dt * pending_.acceleration.*c);
  };
  const ChannelWork work{channel(&ChannelWork::collision_grain), channel(&ChannelWork::friction_grain),
                         channel(&ChannelWork::collision_wall), channel(&ChannelWork::friction_wall)};
  pending_ = {sums.velocity, sums.acceleration};
  // A wall's dissipation is the work of its force relative to the wall; the
  // part along the wall's own displacement over the step, by the same
  // trapezoid, is work the wall does, booked in wall_work.
  double collision_along = 0.0, friction_along = 0.0, wall_work = 0.0;
  for (std::size_t w = 0; w < config_.walls.size(); ++w) {
    const WallPlane& wall = config_.walls[w];
    const Vec3<double> moved = dt * wall.velocity + (frame_.displacement - frame_start);
    collision_along += 0.5 * (start.wall_collision_normal[w] + latest_.wall_collision_normal[w]) * dot(wall.normal, moved);
    friction_along += 0.5 * dot(start.wall_friction[w] + latest_.wall_friction[w], moved);
    wall_work -= 0.5 * dot(start.wall_loads[w].force + latest_.wall_loads[w].force, moved);  // on the grains: -load
    // The onset impulses (contact_law.hpp) along the same displacement, as the force J / dt.
    collision_along += latest_.wall_onset_collision[w] * dot(wall.normal, moved) / dt;
    friction_along += dot(latest_.wall_onset_friction[w], moved) / dt;
    wall_work -= dot(latest_.wall_loads[w].onset_impulse, moved) / dt;
  }
  collision_grain_.add(-work.collision_grain);
  friction_grain_.add(-work.friction_grain);
  collision_wall_.add(collision_along - work.collision_wall);
  friction_wall_.add(friction_along - work.friction_wall);
  wall_work_.add(wall_work);
}

void System::step(double dt, const WallFrame& frame_end) {
  if (failed_) throw Error(failure_kind_, "the system failed earlier and cannot be stepped: " + failure_);
  try {
    reporting_allocation_failures("a step (the neighbour list)", [&] { advance(dt, frame_end); });
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::out_of_memory) {  // the list build stopped half-way: the state is not a step's
      failed_ = true;
      failure_ = e.what();
      failure_kind_ = e.kind();
    }
    throw;
  }
}

void System::step(double dt, double floor_height_end, double floor_velocity_end) {
  WallFrame end{frame_.displacement + dt * frame_.velocity, frame_.velocity};
  end.displacement.z = floor_height_end, end.velocity.z = floor_velocity_end;
  step(dt, end);
}

void System::advance(double dt, const WallFrame& frame_end) {
  check_time_step(dt);
  validate_frame("wall frame at the end of the step", frame_end);
  refresh_forces();
  const ForceEvaluation start = latest_;
  const Vec3<double> frame_start = frame_.displacement;
  // Rebuild the list before a drift that would break it (step_kernels.hpp);
  // if even a list built now would not hold, some grain moves more than half
  // the skin in this one step: drift first, then build the list where the
  // forces are evaluated.
  bool drifted_here = false;
  if (!list_holds_after_drift(dt)) {
    if (holds_for_skin(drift_bound(dt, false).largest_squared)) {
      rebuild_neighbors();
    } else {
      drift_all(dt, config_.gravity, storage_->particles);
      drifted_here = true;
    }
  }
  frame_ = frame_end;
  time_ += dt;
  ++steps_;
  place_walls();
  if (drifted_here) {
    check_inside_walls();  // a non-finite state ends behind the walls
    try {
      rebuild_neighbors();
    } catch (const Error& e) {
      // The drift, the frame and the clock are done: a refusal of the build
      // here (grains driven into each other) ends the system, as the overlap
      // guard would.
      if (e.kind() != ErrorKind::invalid_argument) throw;
      fail(std::string("a step drove grains into each other (") + e.what() +
           "): the time step is too large or the impact too fast");
    }
  }
  PassReport report;
  run_pass(dt, !drifted_here, true, report);
  forces_saw_predicted_velocities_ = true;
  // A deep overlap first: it is the cause where a grain then leaves the box
  // (or, where two coincide, its state becomes NaN).
  if (latest_.overlap_limit_slot >= 0)
    report_deep_overlap(latest_.overlap_limit_slot, "the time step is too large or the impact too fast");
  if (report.first_outside >= 0) report_outside(report.first_outside);
  if (config_.ledger) book_transfers(dt, report.sums, start, frame_start);
}

void System::report_deep_overlap(std::int32_t slot, const char* cause, ErrorKind kind) {
  std::ostringstream s;
  s.precision(6);
  s << "overlap of grain " << storage_->particles.id[slot] << " with ";
  const DeepestOverlap deepest = deepest_overlap(slot);
  if (deepest.partner >= 0)
    s << "grain " << storage_->particles.id[deepest.partner];
  else
    s << wall_text(config_, static_cast<std::size_t>(-1 - deepest.partner));
  s << " is " << deepest.fraction << " of the radius (limit max_overlap_fraction = " << config_.max_overlap_fraction
    << "); " << cause;
  // The host's placement (found where forces are evaluated at a state it
  // set) is refused, not a failure: nothing was stepped, and once the
  // grains are moved apart the system goes on.
  if (kind == ErrorKind::invalid_argument) throw Error(kind, s.str());
  fail(s.str(), kind);
}

System::DeepestOverlap System::deepest_overlap(std::int32_t i) const {
  const ParticleArrays& p = storage_->particles;
  double best = -std::numeric_limits<double>::infinity();
  std::int32_t partner = -1;
  for (std::int32_t k = 0; k < storage_->neighbors.neighbor_count(i); ++k) {
    const std::int32_t j = storage_->neighbors.neighbor(i, k);
    const Vec3<double> d = separation(i, j);
    const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dot(d, d));
    const double fraction = overlap / std::fmin(p.radius[i], p.radius[j]);
    if (fraction > best) best = fraction, partner = j;
  }
  for (std::size_t w = 0; w < config_.walls.size(); ++w) {
    const double fraction = (p.radius[i] - wall_distance(storage_->walls_now[w], p, i)) / p.radius[i];
    if (fraction > best) best = fraction, partner = -1 - static_cast<std::int32_t>(w);
  }
  return {partner, best};
}

Vec3<double> System::separation(std::int32_t i, std::int32_t j) const {
  const ParticleArrays& p = storage_->particles;
  if (!storage_->periods.any) return {p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
  return {minimum_image(p.x[i] - p.x[j], storage_->periods.length[0], storage_->periods.inverse_length[0]),
          minimum_image(p.y[i] - p.y[j], storage_->periods.length[1], storage_->periods.inverse_length[1]),
          minimum_image(p.z[i] - p.z[j], storage_->periods.length[2], storage_->periods.inverse_length[2])};
}

EnergyLedger System::ledger() {
  refresh_forces();
  const ParticleArrays& p = storage_->particles;
  EnergyLedger e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.kinetic_translational += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    e.kinetic_rotational += 0.5 * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]) / p.inv_inertia[i];
    e.gravitational += config_.gravity * p.mass[i] * p.z[i];
  }
  e.contact_elastic = latest_.contact_energy;
  e.collision_grain = collision_grain_.value();
  e.collision_wall = collision_wall_.value();
  e.friction_grain = friction_grain_.value();
  e.friction_wall = friction_wall_.value();
  e.wall_work = wall_work_.value();
  e.baseline_stored = baseline_stored_;
  return e;
}

void System::reset_ledger() {
  baseline_pending_ = false;
  collision_grain_.reset(), collision_wall_.reset(), friction_grain_.reset(), friction_wall_.reset();
  wall_work_.reset();
  baseline_stored_ = 0.0;
  baseline_stored_ = ledger().stored();
}

std::vector<Contact> System::contacts() {
  std::vector<Contact> found;
  contacts(found);
  return found;
}

void System::contacts(std::vector<Contact>& found) {
  refresh_forces();
  reporting_allocation_failures("contacts", [&] { touching_pairs(found); });
}

void System::touching_pairs(std::vector<Contact>& found) const {
  const ParticleArrays& p = storage_->particles;
  found.clear();
  found.reserve(storage_->neighbors.pair_count() / 2);  // each listed pair once: at most this many grain contacts
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::int32_t k = 0; k < storage_->neighbors.neighbor_count(i); ++k) {
      const std::int32_t j = storage_->neighbors.neighbor(i, k);
      if (p.id[j] < p.id[i]) continue;  // each pair once
      const Vec3<double> d = separation(static_cast<std::int32_t>(i), j);
      const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dot(d, d));
      if (overlap <= 0.0) continue;
      found.push_back({p.id[i], p.id[j], -1, overlap});
      describe_contact(i, j, found.back());
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t w = 0; w < config_.walls.size(); ++w) {
      const double overlap = p.radius[i] - wall_distance(storage_->walls_now[w], p, i);
      if (overlap <= 0.0) continue;
      found.push_back({p.id[i], -1, static_cast<std::int32_t>(w), overlap});
      describe_contact(i, -1 - static_cast<std::int32_t>(w), found.back());
    }
  }
}

std::size_t System::memory_bytes() const {
  return storage_->particles.memory_bytes() + storage_->neighbors.memory_bytes() +
         slot_of_id_.capacity() * sizeof(std::int32_t);
}

Vec3<double> System::contact_force(std::int32_t id) {
  refresh_forces();
  const std::int32_t s = slot_of(id);
  return {storage_->particles.fx[s], storage_->particles.fy[s], storage_->particles.fz[s]};
}

Vec3<double> System::contact_torque(std::int32_t id) {
  refresh_forces();
  const std::int32_t s = slot_of(id);
  return {storage_->particles.tx[s], storage_->particles.ty[s], storage_->particles.tz[s]};
}

}  // namespace pdem
