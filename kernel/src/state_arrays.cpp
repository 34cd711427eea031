// SPDX-License-Identifier: MIT
// The System's state and results as whole arrays in id order (system.hpp:
// "Every grain's state at once"), and the contact law's view of each
// contact (System::contacts). The grains' slots are reordered at every
// neighbour-list build; slot_of_id_ maps a host's id to its slot, so each
// call is one pass over the grains.
#include <cmath>
#include <limits>
#include <sstream>

#include "pdem/system.hpp"
#include "step_kernels.hpp"
#include "system_storage.hpp"
#include "validation.hpp"

namespace pdem {

void System::check_length(const char* what, std::size_t length, std::size_t per_grain) const {
  if (length == per_grain * storage_->particles.size()) return;
  std::ostringstream s;
  s << what << ": the array must hold " << per_grain * storage_->particles.size() << " values ("
    << storage_->particles.size() << " grains";
  if (per_grain > 1) s << " x " << per_grain;
  s << ") (got " << length << ")";
  throw Error(ErrorKind::invalid_argument, s.str());
}

std::int32_t System::add_particles(std::span<const ParticleState> states) {
  const std::size_t limit = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  if (states.size() > limit - storage_->particles.size())
    throw Error(ErrorKind::invalid_argument, "add_particles: at most 2^31 - 1 particles in all (have " +
                                                 std::to_string(storage_->particles.size()) + ", adding " +
                                                 std::to_string(states.size()) + ")");
  for (std::size_t k = 0; k < states.size(); ++k) {
    try {
      validate_particle(states[k], config_, storage_->walls_now.data());
    } catch (const Error& e) {
      throw Error(e.kind(), "add_particles: grain " + std::to_string(k) + " of those added: " + e.what());
    }
  }
  reserve(storage_->particles.size() + states.size());  // then adding allocates nothing, and cannot fail half-way
  const auto first = static_cast<std::int32_t>(storage_->particles.size());
  for (const ParticleState& state : states) append_particle(state);
  return first;
}

namespace {

// Copies per-slot arrays out in id order.
void gather(std::span<double> out, const std::vector<std::int32_t>& slot_of_id, const double* a, const double* b,
            const double* c) {
  for (std::size_t k = 0; k < slot_of_id.size(); ++k) {
    const std::int32_t s = slot_of_id[k];
    out[3 * k] = a[s], out[3 * k + 1] = b[s], out[3 * k + 2] = c[s];
  }
}

}  // namespace

void System::get_positions(std::span<double> xyz) const {
  check_length("get_positions", xyz.size(), 3);
  gather(xyz, slot_of_id_, storage_->particles.x.data(), storage_->particles.y.data(), storage_->particles.z.data());
}

void System::get_velocities(std::span<double> xyz) const {
  check_length("get_velocities", xyz.size(), 3);
  gather(xyz, slot_of_id_, storage_->particles.vx.data(), storage_->particles.vy.data(), storage_->particles.vz.data());
}

void System::get_angular_velocities(std::span<double> xyz) const {
  check_length("get_angular_velocities", xyz.size(), 3);
  gather(xyz, slot_of_id_, storage_->particles.wx.data(), storage_->particles.wy.data(), storage_->particles.wz.data());
}

void System::get_radii(std::span<double> radii) const {
  check_length("get_radii", radii.size(), 1);
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) radii[k] = storage_->particles.radius[slot_of_id_[k]];
}

void System::get_masses(std::span<double> masses) const {
  check_length("get_masses", masses.size(), 1);
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) masses[k] = storage_->particles.mass[slot_of_id_[k]];
}

void System::get_inertias(std::span<double> inertias) const {
  check_length("get_inertias", inertias.size(), 1);
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k)
    inertias[k] = 1.0 / storage_->particles.inv_inertia[slot_of_id_[k]];
}

void System::get_forces(std::span<double> xyz) {
  check_length("get_forces", xyz.size(), 3);
  refresh_forces();
  gather(xyz, slot_of_id_, storage_->particles.fx.data(), storage_->particles.fy.data(), storage_->particles.fz.data());
}

void System::get_torques(std::span<double> xyz) {
  check_length("get_torques", xyz.size(), 3);
  refresh_forces();
  gather(xyz, slot_of_id_, storage_->particles.tx.data(), storage_->particles.ty.data(), storage_->particles.tz.data());
}

namespace {

// Checks every grain's would-be state with validate_particle before anything
// is written; a refusal names the call and the grain.
template <class Changed>
void validate_all(const char* what, const ParticleArrays& p, const std::vector<std::int32_t>& slot_of_id,
                  const SystemConfig& config, const WallNow* walls, Changed&& changed) {
  for (std::size_t k = 0; k < slot_of_id.size(); ++k) {
    const std::int32_t s = slot_of_id[k];
    ParticleState state{{p.x[s], p.y[s], p.z[s]}, {p.vx[s], p.vy[s], p.vz[s]}, {p.wx[s], p.wy[s], p.wz[s]},
                        p.radius[s], p.mass[s], 1.0 / p.inv_inertia[s]};
    changed(k, state);
    try {
      validate_particle(state, config, walls);
    } catch (const Error& e) {
      throw Error(e.kind(), std::string(what) + ": grain " + std::to_string(k) + ": " + e.what());
    }
  }
}

// Whether every position of xyz (id order) is finite and in front of every
// wall by at least (1 - max_overlap_fraction) of its grain's radius, as
// validate_particle requires: a host that sets the positions every step
// pays this instead of a full validation (the radii, masses and spins stay
// as they were checked). Loops without branches over the grains, one wall at
// a time, which the compiler vectorises; `least` is scratch room, kept.
bool positions_acceptable(std::span<const double> xyz, const ParticleArrays& p,
                          const std::vector<std::int32_t>& slot_of_id, const SystemConfig& config, const WallNow* walls,
                          std::vector<double>& least) {
  const std::size_t n = slot_of_id.size();
  const double reach = 1.0 - config.max_overlap_fraction;
  least.resize(n);
  for (std::size_t k = 0; k < n; ++k) least[k] = reach * p.radius[slot_of_id[k]];
  const double* r = xyz.data();
  // The grains refused, counted in a double (a sum of 0s and 1s, exact to
  // 2^53): GCC vectorises the comparisons of this form, not an integer
  // flag's. Every comparison with NaN is false, so a NaN coordinate is refused.
  double refused = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double sum = r[3 * k] + r[3 * k + 1] + r[3 * k + 2];
    refused += sum - sum == 0.0 ? 0.0 : 1.0;  // NaN for a coordinate that is NaN or infinite
  }
  for (std::size_t w = 0; w < config.walls.size(); ++w) {
    const double nx = walls[w].normal[0], ny = walls[w].normal[1], nz = walls[w].normal[2], offset = walls[w].offset;
    for (std::size_t k = 0; k < n; ++k)
      refused += nx * r[3 * k] + ny * r[3 * k + 1] + nz * r[3 * k + 2] - offset >= least[k] ? 0.0 : 1.0;
  }
  return refused == 0.0;
}

}  // namespace

void System::set_positions(std::span<const double> xyz) {
  check_length("set_positions", xyz.size(), 3);
  // The full validation only to name the grain at fault.
  if (!positions_acceptable(xyz, storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
                            storage_->scratch))
    validate_all("set_positions", storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
                 [&](std::size_t k, ParticleState& s) {
                   s.position = {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
                 });
  ParticleArrays& p = storage_->particles;
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) {
    const std::int32_t s = slot_of_id_[k];
    p.x[s] = xyz[3 * k], p.y[s] = xyz[3 * k + 1], p.z[s] = xyz[3 * k + 2];
  }
  forces_current_ = false;  // and the evaluation then measures the next drift's criterion from here
  walls_checked_ = true;    // every grain was found in front of the walls just now
  // The list holds while it would for a drift to here (System::drift_bound
  // with dt = 0: each grain's displacement from the build, less the
  // midpoint of their range).
  if (neighbors_current_) neighbors_current_ = holds_for_skin(drift_bound(0.0, true).largest_squared);
}

namespace {

bool all_finite(std::span<const double> values) {
  bool finite = true;
  for (const double v : values) finite = finite && std::isfinite(v);
  return finite;
}

}  // namespace

void System::set_velocities(std::span<const double> xyz) {
  check_length("set_velocities", xyz.size(), 3);
  // Any finite velocity is allowed: the check runs only to name a grain that is not.
  if (!all_finite(xyz))
    validate_all("set_velocities", storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
                 [&](std::size_t k, ParticleState& s) {
                   s.velocity = {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
                 });
  ParticleArrays& p = storage_->particles;
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) {
    const std::int32_t s = slot_of_id_[k];
    p.vx[s] = xyz[3 * k], p.vy[s] = xyz[3 * k + 1], p.vz[s] = xyz[3 * k + 2];
  }
  forces_current_ = false;  // the damping and friction forces depend on the velocities
}

void System::set_angular_velocities(std::span<const double> xyz) {
  check_length("set_angular_velocities", xyz.size(), 3);
  if (!all_finite(xyz))
    validate_all("set_angular_velocities", storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
                 [&](std::size_t k, ParticleState& s) {
                   s.angular_velocity = {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]};
                 });
  ParticleArrays& p = storage_->particles;
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) {
    const std::int32_t s = slot_of_id_[k];
    p.wx[s] = xyz[3 * k], p.wy[s] = xyz[3 * k + 1], p.wz[s] = xyz[3 * k + 2];
  }
  forces_current_ = false;
}

void System::set_radii(std::span<const double> radii) {
  check_length("set_radii", radii.size(), 1);
  validate_all("set_radii", storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
               [&](std::size_t k, ParticleState& s) { s.radius = radii[k]; });
  ParticleArrays& p = storage_->particles;
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) p.radius[slot_of_id_[k]] = radii[k];
  update_extremes();
  update_limits();  // the skin and cells follow the largest radius: the list is rebuilt
}

void System::set_masses(std::span<const double> masses, std::span<const double> inertias) {
  check_length("set_masses", masses.size(), 1);
  if (!inertias.empty()) check_length("set_masses (inertias)", inertias.size(), 1);
  validate_all("set_masses", storage_->particles, slot_of_id_, config_, storage_->walls_now.data(),
               [&](std::size_t k, ParticleState& s) {
                 s.mass = masses[k];
                 s.inertia = inertias.empty() ? 0.0 : inertias[k];
               });
  ParticleArrays& p = storage_->particles;
  for (std::size_t k = 0; k < slot_of_id_.size(); ++k) {
    const std::int32_t s = slot_of_id_[k];
    p.mass[s] = masses[k];
    p.inv_mass[s] = 1.0 / masses[k];
    const double inertia = inertias.empty() || inertias[k] == 0.0 ? 0.4 * masses[k] * p.radius[s] * p.radius[s]
                                                                   : inertias[k];
    p.inv_inertia[s] = 1.0 / inertia;
  }
  update_extremes();
  // The lightest grain sets the time-step limit; the list does not depend on masses.
  accepted_dt_ = std::numeric_limits<double>::quiet_NaN();
  forces_current_ = false;
}

void System::describe_contact(std::size_t i, std::int32_t j, Contact& contact) const {
  const ParticleArrays& p = storage_->particles;
  const ContactParameters& law = config_.contact;
  const double arm_fraction = law.arm_overlap_fraction();
  // The velocities the latest evaluation saw (ParticleArrays: after a step's
  // kick the predicted ones sit in the kicked arrays).
  const bool predicted = forces_saw_predicted_velocities_;
  auto velocity = [&](std::size_t s) {
    return predicted ? Vec3<double>{p.vx_kicked[s], p.vy_kicked[s], p.vz_kicked[s]}
                     : Vec3<double>{p.vx[s], p.vy[s], p.vz[s]};
  };
  auto spin = [&](std::size_t s) {
    return predicted ? Vec3<double>{p.wx_kicked[s], p.wy_kicked[s], p.wz_kicked[s]}
                     : Vec3<double>{p.wx[s], p.wy[s], p.wz[s]};
  };
  const double a = contact.overlap;
  Vec3<double> normal, contact_velocity;
  if (j >= 0) {
    const Vec3<double> d = separation(static_cast<std::int32_t>(i), j);
    normal = (1.0 / std::sqrt(dot(d, d))) * d;
    contact_velocity = velocity(i) - velocity(static_cast<std::size_t>(j));
    if (law.has_tangential_force())  // the pass's expression (scalar_kernels.cpp)
      contact_velocity = contact_velocity - cross((p.radius[i] - arm_fraction * a) * spin(i) +
                                                      (p.radius[j] - arm_fraction * a) * spin(static_cast<std::size_t>(j)),
                                                  normal);
  } else {
    const WallNow& wall = storage_->walls_now[static_cast<std::size_t>(-1 - j)];
    normal = {wall.normal[0], wall.normal[1], wall.normal[2]};
    contact_velocity = velocity(i) - Vec3<double>{wall.velocity[0], wall.velocity[1], wall.velocity[2]};
    if (law.has_tangential_force())
      contact_velocity = contact_velocity - (p.radius[i] - 2.0 * arm_fraction * a) * cross(spin(i), normal);
  }
  const ContactResponse<double> c = contact_response<double>(law, a, normal, contact_velocity);
  contact.normal = normal;
  contact.normal_force = c.normal_force;
  contact.tangential_force = c.tangential_force;
  contact.collision_power = (c.normal_force - c.elastic_force) * c.approach_speed;
  const Vec3<double> tangential_velocity = contact_velocity - dot(contact_velocity, normal) * normal;
  contact.friction_power = -dot(c.tangential_force, tangential_velocity);
}

void System::get_dissipation_rates(std::span<GrainDissipation> rates) {
  check_length("get_dissipation_rates", rates.size(), 1);
  contacts(rate_contacts_);
  for (GrainDissipation& r : rates) r = GrainDissipation{};
  for (const Contact& c : rate_contacts_) {
    if (c.other >= 0) {
      for (const std::int32_t id : {c.particle, c.other}) {
        rates[id].collision_grain += 0.5 * c.collision_power;
        rates[id].friction_grain += 0.5 * c.friction_power;
      }
    } else {
      rates[c.particle].collision_wall += c.collision_power;
      rates[c.particle].friction_wall += c.friction_power;
    }
  }
}

}  // namespace pdem
