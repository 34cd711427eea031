#include "scalar_forces.hpp"

#include <cmath>

#include "wall_contacts.hpp"

namespace pdem {
namespace {

template <bool NormalDamping, bool Tangential, bool Ledger>
void evaluate_forces(const ContactParameters& law, const BoxGeometry& box, double floor_z, double floor_vz,
                     const NeighborList& neighbors, ParticleArrays& p, ForceEvaluation& result, int /*threads: serial*/) {
  result = ForceEvaluation{};
  const std::size_t n = p.size();
  const double arm_fraction = law.arm_overlap_fraction();
  const std::int32_t* offsets = neighbors.offsets();
  const std::int32_t* list = neighbors.neighbors();
  LedgerChannels& ch = p.channels;

  for (std::size_t i = 0; i < n; ++i) {
    const Vec3<double> ri{p.x[i], p.y[i], p.z[i]};
    const Vec3<double> vi{p.vx[i], p.vy[i], p.vz[i]};
    const Vec3<double> wi{p.wx[i], p.wy[i], p.wz[i]};
    const double radius_i = p.radius[i];
    Vec3<double> force{0.0, 0.0, 0.0};
    Vec3<double> torque{0.0, 0.0, 0.0};
    Vec3<double> collision{0.0, 0.0, 0.0};
    Vec3<double> friction{0.0, 0.0, 0.0};
    for (std::int32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const std::int32_t j = list[k];
      const Vec3<double> separation = ri - Vec3<double>{p.x[j], p.y[j], p.z[j]};
      const double contact_distance = radius_i + p.radius[j];
      const double distance_squared = dot(separation, separation);
      if (distance_squared >= contact_distance * contact_distance) continue;
      const double distance = std::sqrt(distance_squared);
      const Vec3<double> normal = (1.0 / distance) * separation;
      const double overlap = contact_distance - distance;
      const double arm_i = radius_i - arm_fraction * overlap;
      const double arm_j = p.radius[j] - arm_fraction * overlap;
      const Vec3<double> spin_sum = arm_i * wi + arm_j * Vec3<double>{p.wx[j], p.wy[j], p.wz[j]};
      const Vec3<double> contact_velocity =
          (vi - Vec3<double>{p.vx[j], p.vy[j], p.vz[j]}) - cross(spin_sum, normal);
      const auto c = contact_response<double, NormalDamping, Tangential>(law, overlap, normal, contact_velocity);
      force = force + c.normal_force * normal;
      if constexpr (Tangential) {
        force = force + c.tangential_force;
        torque = torque - arm_i * cross(normal, c.tangential_force);
        friction = friction + c.tangential_force;
      }
      if constexpr (NormalDamping) collision = collision + (c.normal_force - c.elastic_force) * normal;
      // Each pair is visited from both sides: each visit books half its energy.
      result.contact_energy += 0.5 * c.elastic_energy;
      const double fraction = overlap / std::fmin(radius_i, p.radius[j]);
      if (fraction > result.deepest_overlap_fraction) {
        result.deepest_overlap_fraction = fraction;
        result.deepest_slot = static_cast<std::int32_t>(i);
        result.deepest_other = j;
      }
    }
    p.fx[i] = force.x, p.fy[i] = force.y, p.fz[i] = force.z;
    p.tx[i] = torque.x, p.ty[i] = torque.y, p.tz[i] = torque.z;
    if constexpr (Ledger) {
      ch.collision_grain_x[i] = collision.x, ch.collision_grain_y[i] = collision.y, ch.collision_grain_z[i] = collision.z;
      ch.friction_grain_x[i] = friction.x, ch.friction_grain_y[i] = friction.y, ch.friction_grain_z[i] = friction.z;
      ch.friction_torque_grain_x[i] = torque.x, ch.friction_torque_grain_y[i] = torque.y;
      ch.friction_torque_grain_z[i] = torque.z;
      ch.collision_wall_x[i] = ch.collision_wall_y[i] = ch.collision_wall_z[i] = 0.0;
      ch.friction_wall_x[i] = ch.friction_wall_y[i] = ch.friction_wall_z[i] = 0.0;
    }
  }

  add_wall_contacts<NormalDamping, Tangential, Ledger>(law, box, floor_z, floor_vz, neighbors, p, result);
}

}  // namespace

ForceKernel select_scalar_kernel(bool damping, bool tangential, bool ledger) {
  const ForceKernel table[2][2][2] = {
      {{evaluate_forces<false, false, false>, evaluate_forces<false, false, true>},
       {evaluate_forces<false, true, false>, evaluate_forces<false, true, true>}},
      {{evaluate_forces<true, false, false>, evaluate_forces<true, false, true>},
       {evaluate_forces<true, true, false>, evaluate_forces<true, true, true>}}};
  return table[damping][tangential][ledger];
}

}  // namespace pdem
