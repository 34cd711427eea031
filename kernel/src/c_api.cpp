// SPDX-License-Identifier: MIT
// pdem.h: the C interface over pdem::System. Each entry point catches every
// exception, keeps its text for pdem_last_error() and returns a status, so
// that no C++ exception crosses into a C or Fortran caller.
#include "pdem/pdem.h"

#include <cmath>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <vector>

#include "pdem/system.hpp"

struct pdem_config {
  pdem::SystemConfig config;
};

struct pdem_system {
  explicit pdem_system(const pdem::SystemConfig& config) : system(config) {}
  pdem::System system;
  std::vector<pdem::Contact> contacts;  // pdem_get_contacts' scratch, its room kept between calls
};

namespace {

thread_local std::string last_error;
// Where even the message could not be kept (no memory): this text instead.
thread_local const char* last_error_fallback = nullptr;

// Keeps "function: what" for pdem_last_error() and returns the status; never throws.
int fail(int status, const char* function, const char* what) noexcept {
  try {
    last_error.assign(function).append(": ").append(what);
    last_error_fallback = nullptr;
  } catch (...) {
    last_error_fallback = "out of memory (the error's own message could not be kept)";
  }
  return status;
}

// Runs `call`, turning what it throws into a status and pdem_last_error()'s text.
template <class Call>
int guarded(const char* function, Call&& call) noexcept {
  try {
    call();
    return PDEM_OK;
  } catch (const pdem::Error& e) {
    const int status = e.kind() == pdem::ErrorKind::invalid_argument ? PDEM_ERROR_INVALID_ARGUMENT
                       : e.kind() == pdem::ErrorKind::unstable       ? PDEM_ERROR_UNSTABLE
                                                                     : PDEM_ERROR_OUT_OF_MEMORY;
    return fail(status, function, e.what());
  } catch (const std::bad_alloc&) {
    return fail(PDEM_ERROR_OUT_OF_MEMORY, function, "out of memory");
  } catch (const std::exception& e) {
    return fail(PDEM_ERROR_INTERNAL, function, e.what());
  } catch (...) {
    return fail(PDEM_ERROR_INTERNAL, function, "unknown error");
  }
}

void require_pointer(const void* pointer, const char* name) {
  if (pointer == nullptr) throw pdem::Error(pdem::ErrorKind::invalid_argument, std::string(name) + " must not be NULL");
}

// The caller's count, which must be the number of grains.
std::size_t checked_count(const pdem::System& system, std::int64_t count) {
  if (count < 0 || static_cast<std::uint64_t>(count) != system.size())
    throw pdem::Error(pdem::ErrorKind::invalid_argument, "count must equal the number of grains, " +
                                                             std::to_string(system.size()) + " (got " +
                                                             std::to_string(count) + ")");
  return static_cast<std::size_t>(count);
}

bool as_flag(double value, const std::string& key) {
  if (value != 0.0 && value != 1.0)
    throw pdem::Error(pdem::ErrorKind::invalid_argument, key + " must be 0 or 1 (got " + std::to_string(value) + ")");
  return value == 1.0;
}

int as_integer(double value, const std::string& key, int low, int high) {
  if (!(value >= low && value <= high && value == std::floor(value)))
    throw pdem::Error(pdem::ErrorKind::invalid_argument, key + " must be an integer in [" + std::to_string(low) + ", " +
                                                             std::to_string(high) + "] (got " +
                                                             std::to_string(value) + ")");
  return static_cast<int>(value);
}

constexpr const char* config_keys =
    "contact.kn, contact.gamma_n, contact.gamma_t, contact.mu, contact.clamp, contact.torque_arm, "
    "contact.onset_correction, gravity, skin_fraction, max_overlap_fraction, max_impact_speed, ledger, "
    "specialize, threads, instruction_set";

// The setting `key` of `c` (a number, a 0/1 flag or an integer code); set:
// write *value, else read it into *value.
void access(pdem::SystemConfig& c, const std::string& key, double* value, bool set) {
  auto number = [&](double& field) {
    if (set) field = *value; else *value = field;
  };
  auto flag = [&](bool& field) {
    if (set) field = as_flag(*value, key); else *value = field ? 1.0 : 0.0;
  };
  if (key == "contact.kn") return number(c.contact.kn);
  if (key == "contact.gamma_n") return number(c.contact.gamma_n);
  if (key == "contact.gamma_t") return number(c.contact.gamma_t);
  if (key == "contact.mu") return number(c.contact.mu);
  if (key == "contact.clamp") return flag(c.contact.clamp);
  if (key == "contact.onset_correction") return flag(c.contact.onset_correction);
  if (key == "contact.torque_arm") {
    if (set) c.contact.torque_arm = static_cast<pdem::TorqueArm>(as_integer(*value, key, 0, 1));
    else *value = static_cast<int>(c.contact.torque_arm);
    return;
  }
  if (key == "gravity") return number(c.gravity);
  if (key == "skin_fraction") return number(c.skin_fraction);
  if (key == "max_overlap_fraction") return number(c.max_overlap_fraction);
  if (key == "max_impact_speed") return number(c.max_impact_speed);
  if (key == "ledger") return flag(c.ledger);
  if (key == "specialize") return flag(c.specialize);
  if (key == "threads") {
    if (set)
      c.threads = as_integer(*value, key, 0, pdem::max_kernel_threads);
    else
      *value = c.threads;
    return;
  }
  if (key == "instruction_set") {
    if (set) c.instruction_set = static_cast<pdem::InstructionSet>(as_integer(*value, key, 0, 3));
    else *value = static_cast<int>(c.instruction_set);
    return;
  }
  throw pdem::Error(pdem::ErrorKind::invalid_argument,
                    "unknown setting \"" + key + "\"; the settings are " + config_keys);
}

pdem::Vec3<double> vec3(const double* v) { return {v[0], v[1], v[2]}; }

}  // namespace

extern "C" {

const char* pdem_version(void) { return PDEM_VERSION; }
const char* pdem_last_error(void) { return last_error_fallback ? last_error_fallback : last_error.c_str(); }

int pdem_config_create(pdem_config** config) {
  return guarded("pdem_config_create", [&] {
    require_pointer(config, "config");
    *config = nullptr;
    *config = new pdem_config;
  });
}

void pdem_config_destroy(pdem_config* config) { delete config; }

int pdem_config_set(pdem_config* config, const char* key, double value) {
  return guarded("pdem_config_set", [&] {
    require_pointer(config, "config"), require_pointer(key, "key");
    pdem::SystemConfig changed = config->config;  // unchanged on a refusal
    access(changed, key, &value, true);
    config->config = changed;
  });
}

int pdem_config_get(const pdem_config* config, const char* key, double* value) {
  return guarded("pdem_config_get", [&] {
    require_pointer(config, "config"), require_pointer(key, "key"), require_pointer(value, "value");
    pdem::SystemConfig copy = config->config;
    double read = 0.0;
    access(copy, key, &read, false);
    *value = read;
  });
}

int pdem_config_clear_walls(pdem_config* config) {
  return guarded("pdem_config_clear_walls", [&] {
    require_pointer(config, "config");
    config->config.walls.clear();
  });
}

int pdem_config_add_wall(pdem_config* config, const double normal[3], const double point[3], const double velocity[3],
                         const char* name) {
  return guarded("pdem_config_add_wall", [&] {
    require_pointer(config, "config"), require_pointer(normal, "normal"), require_pointer(point, "point");
    if (config->config.walls.size() >= static_cast<std::size_t>(pdem::max_walls))
      throw pdem::Error(pdem::ErrorKind::invalid_argument,
                        "at most " + std::to_string(pdem::max_walls) + " walls (this would be wall " +
                            std::to_string(config->config.walls.size()) + ")");
    pdem::WallPlane wall;
    wall.normal = vec3(normal), wall.point = vec3(point);
    if (velocity) wall.velocity = vec3(velocity);
    if (name) wall.name = name;
    config->config.walls.push_back(wall);
  });
}

int pdem_config_set_periodic(pdem_config* config, int axis, double low, double length) {
  return guarded("pdem_config_set_periodic", [&] {
    require_pointer(config, "config");
    if (axis < 0 || axis > 2)
      throw pdem::Error(pdem::ErrorKind::invalid_argument,
                        "axis must be 0, 1 or 2 (x, y, z) (got " + std::to_string(axis) + ")");
    config->config.periodic[axis] = {low, length};
  });
}

int pdem_system_create(const pdem_config* config, pdem_system** system) {
  return guarded("pdem_system_create", [&] {
    require_pointer(config, "config"), require_pointer(system, "system");
    *system = nullptr;
    *system = new pdem_system(config->config);
  });
}

void pdem_system_destroy(pdem_system* system) { delete system; }

int pdem_add_particles(pdem_system* system, int64_t count, const double* positions, const double* velocities,
                       const double* angular_velocities, const double* radii, const double* masses,
                       const double* inertias, int32_t* first_id) {
  return guarded("pdem_add_particles", [&] {
    require_pointer(system, "system");
    if (count < 0 || count > INT32_MAX)
      throw pdem::Error(pdem::ErrorKind::invalid_argument,
                        "count must be in [0, 2^31 - 1] (got " + std::to_string(count) + ")");
    if (count > 0) require_pointer(positions, "positions"), require_pointer(radii, "radii"), require_pointer(masses, "masses");
    std::vector<pdem::ParticleState> states(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < states.size(); ++k) {
      pdem::ParticleState& s = states[k];
      s.position = vec3(positions + 3 * k);
      if (velocities) s.velocity = vec3(velocities + 3 * k);
      if (angular_velocities) s.angular_velocity = vec3(angular_velocities + 3 * k);
      s.radius = radii[k], s.mass = masses[k];
      s.inertia = inertias ? inertias[k] : 0.0;
    }
    const std::int32_t first = system->system.add_particles(states);
    if (first_id) *first_id = first;
  });
}

int pdem_particle_count(const pdem_system* system, int64_t* count) {
  return guarded("pdem_particle_count", [&] {
    require_pointer(system, "system"), require_pointer(count, "count");
    *count = static_cast<int64_t>(system->system.size());
  });
}

}  // extern "C"

namespace {

// A whole-array call: the handle and the count checked, then the System's
// span call on the caller's array (`per` values a grain).
template <class Handle, class Value, class Call>
int whole_array(const char* function, Handle* system, int64_t count, Value* values, std::size_t per, Call&& call) {
  return guarded(function, [&] {
    require_pointer(system, "system");
    const std::size_t n = checked_count(system->system, count);
    if (n > 0) require_pointer(values, "the array");
    call(system->system, std::span<Value>(values, per * n));
  });
}

}  // namespace

extern "C" {

int pdem_get_positions(const pdem_system* s, int64_t count, double* xyz) {
  return whole_array("pdem_get_positions", s, count, xyz, 3, [](auto& sys, auto a) { sys.get_positions(a); });
}
int pdem_get_velocities(const pdem_system* s, int64_t count, double* xyz) {
  return whole_array("pdem_get_velocities", s, count, xyz, 3, [](auto& sys, auto a) { sys.get_velocities(a); });
}
int pdem_get_angular_velocities(const pdem_system* s, int64_t count, double* xyz) {
  return whole_array("pdem_get_angular_velocities", s, count, xyz, 3,
                     [](auto& sys, auto a) { sys.get_angular_velocities(a); });
}
int pdem_get_radii(const pdem_system* s, int64_t count, double* radii) {
  return whole_array("pdem_get_radii", s, count, radii, 1, [](auto& sys, auto a) { sys.get_radii(a); });
}
int pdem_get_masses(const pdem_system* s, int64_t count, double* masses) {
  return whole_array("pdem_get_masses", s, count, masses, 1, [](auto& sys, auto a) { sys.get_masses(a); });
}
int pdem_get_inertias(const pdem_system* s, int64_t count, double* inertias) {
  return whole_array("pdem_get_inertias", s, count, inertias, 1, [](auto& sys, auto a) { sys.get_inertias(a); });
}
int pdem_set_positions(pdem_system* s, int64_t count, const double* xyz) {
  return whole_array("pdem_set_positions", s, count, xyz, 3, [](auto& sys, auto a) { sys.set_positions(a); });
}
int pdem_set_velocities(pdem_system* s, int64_t count, const double* xyz) {
  return whole_array("pdem_set_velocities", s, count, xyz, 3, [](auto& sys, auto a) { sys.set_velocities(a); });
}
int pdem_set_angular_velocities(pdem_system* s, int64_t count, const double* xyz) {
  return whole_array("pdem_set_angular_velocities", s, count, xyz, 3,
                     [](auto& sys, auto a) { sys.set_angular_velocities(a); });
}
int pdem_set_radii(pdem_system* s, int64_t count, const double* radii) {
  return whole_array("pdem_set_radii", s, count, radii, 1, [](auto& sys, auto a) { sys.set_radii(a); });
}
int pdem_get_forces(pdem_system* s, int64_t count, double* xyz) {
  return whole_array("pdem_get_forces", s, count, xyz, 3, [](auto& sys, auto a) { sys.get_forces(a); });
}
int pdem_get_torques(pdem_system* s, int64_t count, double* xyz) {
  return whole_array("pdem_get_torques", s, count, xyz, 3, [](auto& sys, auto a) { sys.get_torques(a); });
}

int pdem_set_masses(pdem_system* system, int64_t count, const double* masses, const double* inertias) {
  return guarded("pdem_set_masses", [&] {
    require_pointer(system, "system");
    const std::size_t n = checked_count(system->system, count);
    if (n > 0) require_pointer(masses, "masses");
    system->system.set_masses(std::span<const double>(masses, n),
                              inertias ? std::span<const double>(inertias, n) : std::span<const double>());
  });
}

int pdem_evaluate_forces(pdem_system* system) {
  return guarded("pdem_evaluate_forces", [&] {
    require_pointer(system, "system");
    system->system.evaluate_forces();
  });
}

int pdem_get_dissipation_rates(pdem_system* system, int64_t count, double* rates) {
  return guarded("pdem_get_dissipation_rates", [&] {
    require_pointer(system, "system");
    const std::size_t n = checked_count(system->system, count);
    if (n > 0) require_pointer(rates, "rates");
    std::vector<pdem::GrainDissipation> per_grain(n);
    system->system.get_dissipation_rates(per_grain);
    for (std::size_t k = 0; k < n; ++k) {
      rates[4 * k] = per_grain[k].collision_grain, rates[4 * k + 1] = per_grain[k].friction_grain;
      rates[4 * k + 2] = per_grain[k].collision_wall, rates[4 * k + 3] = per_grain[k].friction_wall;
    }
  });
}

int pdem_get_contacts(pdem_system* system, int64_t capacity, int64_t* count, int32_t* particle, int32_t* other,
                      int32_t* wall, double* overlap, double* normal, double* normal_force, double* tangential_force,
                      double* collision_power, double* friction_power) {
  return guarded("pdem_get_contacts", [&] {
    require_pointer(system, "system"), require_pointer(count, "count");
    std::vector<pdem::Contact>& contacts = system->contacts;
    system->system.contacts(contacts);
    const auto found = static_cast<int64_t>(contacts.size());
    *count = found;  // refused or not
    if (capacity != 0 && capacity < found)
      throw pdem::Error(pdem::ErrorKind::invalid_argument,
                        "capacity " + std::to_string(capacity) + " is below the " + std::to_string(found) +
                            " contacts (pass capacity 0 to ask for their number)");
    if (capacity == 0) return;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const pdem::Contact& c = contacts[k];
      if (particle) particle[k] = c.particle;
      if (other) other[k] = c.other;
      if (wall) wall[k] = c.wall;
      if (overlap) overlap[k] = c.overlap;
      if (normal) normal[3 * k] = c.normal.x, normal[3 * k + 1] = c.normal.y, normal[3 * k + 2] = c.normal.z;
      if (normal_force) normal_force[k] = c.normal_force;
      if (tangential_force)
        tangential_force[3 * k] = c.tangential_force.x, tangential_force[3 * k + 1] = c.tangential_force.y,
                             tangential_force[3 * k + 2] = c.tangential_force.z;
      if (collision_power) collision_power[k] = c.collision_power;
      if (friction_power) friction_power[k] = c.friction_power;
    }
  });
}

int pdem_set_wall_frame(pdem_system* system, const double displacement[3], const double velocity[3]) {
  return guarded("pdem_set_wall_frame", [&] {
    require_pointer(system, "system"), require_pointer(displacement, "displacement"), require_pointer(velocity, "velocity");
    system->system.set_wall_frame({vec3(displacement), vec3(velocity)});
  });
}

int pdem_step(pdem_system* system, double dt, const double displacement_end[3], const double velocity_end[3]) {
  return guarded("pdem_step", [&] {
    require_pointer(system, "system"), require_pointer(displacement_end, "displacement_end");
    require_pointer(velocity_end, "velocity_end");
    system->system.step(dt, pdem::WallFrame{vec3(displacement_end), vec3(velocity_end)});
  });
}

int pdem_run(pdem_system* system, double dt, int64_t steps) {
  return guarded("pdem_run", [&] {
    require_pointer(system, "system");
    if (steps < 0)
      throw pdem::Error(pdem::ErrorKind::invalid_argument, "steps must be >= 0 (got " + std::to_string(steps) + ")");
    for (int64_t k = 0; k < steps; ++k) system->system.step(dt);
  });
}

int pdem_max_time_step(const pdem_system* system, double* dt) {
  return guarded("pdem_max_time_step", [&] {
    require_pointer(system, "system"), require_pointer(dt, "dt");
    *dt = system->system.max_time_step();
  });
}

int pdem_time(const pdem_system* system, double* time) {
  return guarded("pdem_time", [&] {
    require_pointer(system, "system"), require_pointer(time, "time");
    *time = system->system.time();
  });
}

int pdem_steps(const pdem_system* system, int64_t* steps) {
  return guarded("pdem_steps", [&] {
    require_pointer(system, "system"), require_pointer(steps, "steps");
    *steps = system->system.steps();
  });
}

int pdem_get_ledger(pdem_system* system, pdem_ledger* ledger) {
  return guarded("pdem_get_ledger", [&] {
    require_pointer(system, "system"), require_pointer(ledger, "ledger");
    const pdem::EnergyLedger e = system->system.ledger();
    *ledger = pdem_ledger{e.kinetic_translational, e.kinetic_rotational, e.gravitational, e.contact_elastic,
                          e.collision_grain,       e.collision_wall,     e.friction_grain, e.friction_wall,
                          e.wall_work,             e.baseline_stored,    e.residual()};
  });
}

int pdem_reset_ledger(pdem_system* system) {
  return guarded("pdem_reset_ledger", [&] {
    require_pointer(system, "system");
    system->system.reset_ledger();
  });
}

int pdem_wall_count(const pdem_system* system, int* count) {
  return guarded("pdem_wall_count", [&] {
    require_pointer(system, "system"), require_pointer(count, "count");
    *count = static_cast<int>(system->system.config().walls.size());
  });
}

int pdem_get_wall_loads(pdem_system* system, int count, double* force, double* power, double* onset_impulse) {
  return guarded("pdem_get_wall_loads", [&] {
    require_pointer(system, "system");
    const std::span<const pdem::WallLoad> loads = system->system.wall_loads();
    if (count != static_cast<int>(loads.size()))
      throw pdem::Error(pdem::ErrorKind::invalid_argument, "count must equal the number of walls, " +
                                                               std::to_string(loads.size()) + " (got " +
                                                               std::to_string(count) + ")");
    for (std::size_t w = 0; w < loads.size(); ++w) {
      const pdem::WallLoad& l = loads[w];
      if (force) force[3 * w] = l.force.x, force[3 * w + 1] = l.force.y, force[3 * w + 2] = l.force.z;
      if (power) power[w] = l.power;
      if (onset_impulse)
        onset_impulse[3 * w] = l.onset_impulse.x, onset_impulse[3 * w + 1] = l.onset_impulse.y,
                          onset_impulse[3 * w + 2] = l.onset_impulse.z;
    }
  });
}

}  // extern "C"
