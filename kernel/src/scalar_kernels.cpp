// SPDX-License-Identifier: MIT
// The scalar reference: the drift of every grain, then the contact forces
// written plainly, grain by grain (its neighbours, then the walls),
// followed for each grain by the half-kick, the ledger's sums and the list
// criterion. One template over the features a scene may not need; the
// instance with every feature on is the general kernel, which the
// specialised and vector kernels are tested against.
#include <algorithm>
#include <array>
#include <cmath>

#include "step_kernels.hpp"

namespace pdem {
namespace {

Vec3<double> vector(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

void add(ChannelWork& sum, const ChannelWork& terms) {
  sum.collision_grain += terms.collision_grain, sum.friction_grain += terms.friction_grain;
  sum.collision_wall += terms.collision_wall, sum.friction_wall += terms.friction_wall;
}

// x += dt (v + dt/2 a), v += dt a, spin likewise.
template <bool Rotation>
void drift(double dt, double gravity, ParticleArrays& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ax = p.fx[i] * p.inv_mass[i], ay = p.fy[i] * p.inv_mass[i];
    const double az = p.fz[i] * p.inv_mass[i] - gravity;
    p.x[i] = drifted(p.x[i], p.vx[i], ax, dt);
    p.y[i] = drifted(p.y[i], p.vy[i], ay, dt);
    p.z[i] = drifted(p.z[i], p.vz[i], az, dt);
    p.vx[i] += dt * ax, p.vy[i] += dt * ay, p.vz[i] += dt * az;
    if constexpr (Rotation) {
      p.wx[i] += dt * p.tx[i] * p.inv_inertia[i];
      p.wy[i] += dt * p.ty[i] * p.inv_inertia[i];
      p.wz[i] += dt * p.tz[i] * p.inv_inertia[i];
    }
  }
}

template <bool NormalDamping, bool Tangential, bool Ledger>
void pass(const KernelInput& in, const NeighborList& neighbors, ParticleArrays& p, ForceEvaluation& result,
          PassReport& report) {
  if (in.drift) drift<Tangential>(in.dt, in.gravity, p);
  result.reset(in.wall_count);
  report = PassReport{ChannelSums{}, 0.0, {0.0, 0.0, 0.0}, in.drift ? first_outside(in.walls, in.wall_count, p) : -1};
  ChannelSums& sums = report.sums;
  double low[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, high[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const ContactParameters& law = in.law;
  const double arm_fraction = law.arm_overlap_fraction();
  const PeriodsNow& periods = in.periods;
  const double half_dt = 0.5 * in.dt;
  // The impulse where a contact starts (contact_law.hpp): with a kick, and
  // only where there is a collisional force, whose sqrt onset it corrects.
  const bool onset = NormalDamping && in.kick && law.onset_correction && law.gamma_n > 0.0;
  double largest_excess = 0.0;  // of an overlap over the guard's limit
  auto note_overlap = [&](double excess, std::size_t i) {
    if (excess > largest_excess) largest_excess = excess, result.overlap_limit_slot = static_cast<std::int32_t>(i);
  };

  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3<double> ri{p.x[i], p.y[i], p.z[i]};
    const Vec3<double> vi{p.vx[i], p.vy[i], p.vz[i]};
    const Vec3<double> wi{p.wx[i], p.wy[i], p.wz[i]};
    const double radius_i = p.radius[i];
    const Vec3<double> zero{0.0, 0.0, 0.0};
    Vec3<double> force = zero, torque = zero;
    // Ledger channels: collisional (F_n - F_el) n and frictional F_t forces, from
    // grains and from walls, and the torque from grains.
    Vec3<double> collision = zero, friction = zero, grain_torque = zero, wall_collision = zero, wall_friction = zero;
    // The onset impulses of young contacts (contact_law.hpp): in all, their
    // torque, and their collisional and frictional parts and torque from
    // grains and from walls.
    Vec3<double> onset_total = zero, onset_collision = zero, onset_friction = zero, onset_grain_torque = zero;
    Vec3<double> wall_onset_collision = zero, wall_onset_friction = zero, onset_wall_torque = zero;
    bool has_onset = false;

    for (std::int32_t k = 0; k < neighbors.neighbor_count(i); ++k) {
      const std::int32_t j = neighbors.neighbor(i, k);
      Vec3<double> separation = ri - Vec3<double>{p.x[j], p.y[j], p.z[j]};
      if (periods.any)
        separation = {minimum_image(separation.x, periods.length[0], periods.inverse_length[0]),
                      minimum_image(separation.y, periods.length[1], periods.inverse_length[1]),
                      minimum_image(separation.z, periods.length[2], periods.inverse_length[2])};
      const double contact_distance = radius_i + p.radius[j];
      const double distance_squared = dot(separation, separation);
      if (distance_squared >= contact_distance * contact_distance) continue;
      const double distance = std::sqrt(distance_squared);
      const Vec3<double> normal = (1.0 / distance) * separation;
      const double overlap = contact_distance - distance;
      const double arm_i = radius_i - arm_fraction * overlap;
      Vec3<double> contact_velocity = vi - Vec3<double>{p.vx[j], p.vy[j], p.vz[j]};
      if constexpr (Tangential) {
        // The spin term is normal to n: it matters only to the tangential force.
        const double arm_j = p.radius[j] - arm_fraction * overlap;
        contact_velocity = contact_velocity - cross(arm_i * wi + arm_j * Vec3<double>{p.wx[j], p.wy[j], p.wz[j]}, normal);
      }
      const auto c = contact_response<double, NormalDamping, Tangential>(law, overlap, normal, contact_velocity);
      ++result.law.evaluations, ++result.law.contacts;
      force = force + c.normal_force * normal;
      if constexpr (Tangential) {
        force = force + c.tangential_force;
        grain_torque = grain_torque - arm_i * cross(normal, c.tangential_force);
        friction = friction + c.tangential_force;
      }
      if constexpr (NormalDamping) collision = collision + (c.normal_force - c.elastic_force) * normal;
      if (onset && young_contacts(true, c, overlap, in.dt)) {
        const OnsetImpulse<double> young = onset_impulse(law, true, c, overlap, in.dt);
        const Vec3<double> tangential = young.tangential_fraction * c.tangential_force;
        onset_total = onset_total + young.normal * normal + tangential;
        onset_collision = onset_collision + young.collisional * normal;
        onset_friction = onset_friction + tangential;
        onset_grain_torque = onset_grain_torque - arm_i * cross(normal, tangential);
        has_onset = true;
      }
      // Each pair is visited from both sides: each visit books half its energy.
      result.contact_energy += 0.5 * c.elastic_energy;
      note_overlap(overlap - in.overlap_limit * std::fmin(radius_i, p.radius[j]), i);
    }
    torque = grain_torque;

    // The walls: rigid, massive planes, each moving at its own velocity.
    for (int w = 0; w < in.wall_count; ++w) {
      const WallNow& wall = in.walls[w];
      const Vec3<double> normal = vector(wall.normal);
      const double overlap = radius_i - (dot(ri, normal) - wall.offset);
      if (overlap <= 0.0) continue;
      const double arm = radius_i - 2.0 * arm_fraction * overlap;
      Vec3<double> contact_velocity = vi - vector(wall.velocity);
      if constexpr (Tangential) contact_velocity = contact_velocity - arm * cross(wi, normal);
      const auto c = contact_response<double, NormalDamping, Tangential>(law, overlap, normal, contact_velocity);
      ++result.law.evaluations, ++result.law.contacts;
      const Vec3<double> wall_force = c.normal_force * normal + c.tangential_force;
      force = force + wall_force;
      if constexpr (Tangential) torque = torque - arm * cross(normal, c.tangential_force);
      const double collision_normal = c.normal_force - c.elastic_force;
      wall_collision = wall_collision + collision_normal * normal;
      wall_friction = wall_friction + c.tangential_force;
      result.wall_loads[w].force = result.wall_loads[w].force - wall_force;
      result.wall_collision_normal[w] += collision_normal;
      result.wall_friction[w] = result.wall_friction[w] + c.tangential_force;
      if (onset && young_contacts(true, c, overlap, in.dt)) {
        const OnsetImpulse<double> young = onset_impulse(law, true, c, overlap, in.dt);
        const Vec3<double> tangential = young.tangential_fraction * c.tangential_force;
        const Vec3<double> impulse = young.normal * normal + tangential;
        onset_total = onset_total + impulse;
        wall_onset_collision = wall_onset_collision + young.collisional * normal;
        wall_onset_friction = wall_onset_friction + tangential;
        onset_wall_torque = onset_wall_torque - arm * cross(normal, tangential);
        result.wall_loads[w].onset_impulse = result.wall_loads[w].onset_impulse - impulse;
        result.wall_onset_collision[w] += young.collisional;
        result.wall_onset_friction[w] = result.wall_onset_friction[w] + tangential;
        has_onset = true;
      }
      result.contact_energy += c.elastic_energy;
      note_overlap(overlap - in.overlap_limit * radius_i, i);
    }

    // The second half-kick: v(t+dt) = v_predicted + dt/2 (a(t+dt) - a(t)),
    // and the onset impulses.
    const double inv_mass = p.inv_mass[i], inv_inertia = p.inv_inertia[i];
    const Vec3<double> force_before{p.fx[i], p.fy[i], p.fz[i]};
    const Vec3<double> torque_before{p.tx[i], p.ty[i], p.tz[i]};
    Vec3<double> v = vi, w = wi;
    if (in.kick) {
      v = vi + (half_dt * inv_mass) * (force - force_before) + inv_mass * onset_total;
      if constexpr (Tangential)
        w = wi + (half_dt * inv_inertia) * (torque - torque_before) + inv_inertia * (onset_grain_torque + onset_wall_torque);
      p.vx_kicked[i] = v.x, p.vy_kicked[i] = v.y, p.vz_kicked[i] = v.z;
      if constexpr (Tangential) p.wx_kicked[i] = w.x, p.wy_kicked[i] = w.y, p.wz_kicked[i] = w.z;
    }
    p.fx[i] = force.x, p.fy[i] = force.y, p.fz[i] = force.z;
    if constexpr (Tangential) p.tx[i] = torque.x, p.ty[i] = torque.y, p.tz[i] = torque.z;

    if constexpr (Ledger) {
      const Vec3<double> gravity{0.0, 0.0, in.gravity};
      const Vec3<double> a = inv_mass * force - gravity;
      const Vec3<double> step_velocity = vi - half_dt * (inv_mass * force_before - gravity);  // dx/dt
      auto terms = [&](const Vec3<double>& along) {
        return ChannelWork{dot(collision, along), dot(friction, along), dot(wall_collision, along),
                           dot(wall_friction, along)};
      };
      add(sums.back, terms(step_velocity));
      // An onset impulse J does the work J . dx over the step, booked in
      // `back` as the force 2 J / dt (book_transfers takes dt/2 of it).
      // (Only with a kick, hence a step: dt > 0.)
      const double two_over_dt = has_onset ? 2.0 / in.dt : 0.0;
      if (has_onset) {
        sums.back.collision_grain += two_over_dt * dot(onset_collision, step_velocity);
        sums.back.collision_wall += two_over_dt * dot(wall_onset_collision, step_velocity);
        sums.back.friction_grain += two_over_dt * dot(onset_friction, step_velocity);
        sums.back.friction_wall += two_over_dt * dot(wall_onset_friction, step_velocity);
      }
      add(sums.velocity, terms(v));
      add(sums.acceleration, terms(a));
      if constexpr (Tangential) {
        // The spin part of the frictional work; the walls exert every torque the grains do not.
        const Vec3<double> wall_torque = torque - grain_torque;
        const Vec3<double> b = inv_inertia * torque;
        const Vec3<double> step_spin = wi - (half_dt * inv_inertia) * torque_before;
        auto spin_terms = [&](const Vec3<double>& along) {
          return ChannelWork{0.0, dot(grain_torque, along), 0.0, dot(wall_torque, along)};
        };
        add(sums.back, spin_terms(step_spin));
        if (has_onset) {
          sums.back.friction_grain += two_over_dt * dot(onset_grain_torque, step_spin);
          sums.back.friction_wall += two_over_dt * dot(onset_wall_torque, step_spin);
        }
        add(sums.velocity, spin_terms(w));
        add(sums.acceleration, spin_terms(b));
      }
    }

    // The list criterion after the next drift, by the same expressions as drift().
    {
      const double ax = force.x * inv_mass, ay = force.y * inv_mass, az = force.z * inv_mass - in.gravity;
      const double dx = drifted(p.x[i], v.x, ax, in.dt) - neighbors.reference_x()[i];
      const double dy = drifted(p.y[i], v.y, ay, in.dt) - neighbors.reference_y()[i];
      const double dz = drifted(p.z[i], v.z, az, in.dt) - neighbors.reference_z()[i];
      const double d[3] = {dx, dy, dz};
      for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], d[k]), high[k] = std::max(high[k], d[k]);
      const double ex = dx - in.shift.x, ey = dy - in.shift.y, ez = dz - in.shift.z;
      report.next_displacement_squared = std::max(report.next_displacement_squared, ex * ex + ey * ey + ez * ez);
    }
  }
  report.next_shift = midrange(low, high);
  for (int w = 0; w < in.wall_count; ++w)
    result.wall_loads[w].power = dot(result.wall_loads[w].force, vector(in.walls[w].velocity));
  if (in.kick) p.swap_in_kicked(Tangential);
}

}  // namespace

std::int64_t first_outside(const WallNow* walls, int wall_count, const ParticleArrays& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Written so that a NaN coordinate counts as outside.
    bool inside = std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]);
    for (int w = 0; inside && w < wall_count; ++w) {
      const double* n = walls[w].normal;
      inside = n[0] * p.x[i] + n[1] * p.y[i] + n[2] * p.z[i] >= walls[w].offset;
    }
    if (!inside) return static_cast<std::int64_t>(i);
  }
  return -1;
}

void drift_all(double dt, double gravity, ParticleArrays& p) { drift<true>(dt, gravity, p); }

StepPass select_scalar_pass(bool damping, bool tangential, bool ledger) {
  const StepPass table[2][2][2] = {
      {{pass<false, false, false>, pass<false, false, true>}, {pass<false, true, false>, pass<false, true, true>}},
      {{pass<true, false, false>, pass<true, false, true>}, {pass<true, true, false>, pass<true, true, true>}}};
  return table[damping][tangential][ledger];
}

}  // namespace pdem
