#pragma once
// Grain-wall contacts for every force kernel: the six planes of the box, each
// tested against the grains listed near it at the last neighbour-list build.
// The wall is rigid and massive, moving at (0, 0, floor_vz).

#include <array>
#include <cmath>

#include "pdem/box.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"

namespace pdem {

struct WallPlane {
  Vec3<double> normal;  // inward, towards the grains
  double offset;        // plane: normal . r = offset
};

inline std::array<WallPlane, wall_count> wall_planes(const BoxGeometry& box, double floor_z) {
  return {{
      {{1.0, 0.0, 0.0}, 0.0},
      {{-1.0, 0.0, 0.0}, -box.length_x},
      {{0.0, 1.0, 0.0}, 0.0},
      {{0.0, -1.0, 0.0}, -box.length_y},
      {{0.0, 0.0, 1.0}, floor_z},
      {{0.0, 0.0, -1.0}, -(floor_z + box.height)},
  }};
}

// Adds the wall contacts' forces and torques to those of the grain contacts
// already in p.f* and p.t* (and their ledger channels), and fills the wall
// loads and energies of `result`.
template <bool NormalDamping, bool Tangential, bool Ledger>
void add_wall_contacts(const ContactParameters& law, const BoxGeometry& box, double floor_z, double floor_vz,
                       const NeighborList& neighbors, ParticleArrays& p, ForceEvaluation& result) {
  const double arm_fraction = law.arm_overlap_fraction();
  LedgerChannels& ch = p.channels;
  const Vec3<double> wall_velocity{0.0, 0.0, floor_vz};
  const auto planes = wall_planes(box, floor_z);
  for (int w = 0; w < wall_count; ++w) {
    const WallPlane& plane = planes[w];
    WallLoad& load = result.wall_loads[w];
    for (const std::int32_t i : neighbors.wall_candidates(static_cast<Wall>(w))) {
      const Vec3<double> ri{p.x[i], p.y[i], p.z[i]};
      const double overlap = p.radius[i] - (dot(ri, plane.normal) - plane.offset);
      if (overlap <= 0.0) continue;
      const double arm = p.radius[i] - 2.0 * arm_fraction * overlap;
      const Vec3<double> wi{p.wx[i], p.wy[i], p.wz[i]};
      const Vec3<double> contact_velocity =
          (Vec3<double>{p.vx[i], p.vy[i], p.vz[i]} - wall_velocity) - arm * cross(wi, plane.normal);
      const auto c = contact_response<double, NormalDamping, Tangential>(law, overlap, plane.normal, contact_velocity);
      const Vec3<double> force = c.normal_force * plane.normal + c.tangential_force;
      p.fx[i] += force.x, p.fy[i] += force.y, p.fz[i] += force.z;
      if constexpr (Tangential) {
        const Vec3<double> torque = -arm * cross(plane.normal, c.tangential_force);
        p.tx[i] += torque.x, p.ty[i] += torque.y, p.tz[i] += torque.z;
      }
      load.force = load.force - force;
      const Vec3<double> collision = (c.normal_force - c.elastic_force) * plane.normal;
      result.contact_energy += c.elastic_energy;
      result.wall_force_z += force.z;
      result.wall_collision_force_z += collision.z;
      result.wall_friction_force_z += c.tangential_force.z;
      if constexpr (Ledger) {
        ch.collision_wall_x[i] += collision.x, ch.collision_wall_y[i] += collision.y;
        ch.collision_wall_z[i] += collision.z;
        ch.friction_wall_x[i] += c.tangential_force.x, ch.friction_wall_y[i] += c.tangential_force.y;
        ch.friction_wall_z[i] += c.tangential_force.z;
      }
      const double fraction = overlap / p.radius[i];
      if (fraction > result.deepest_overlap_fraction) {
        result.deepest_overlap_fraction = fraction;
        result.deepest_slot = i;
        result.deepest_other = -1 - w;
      }
    }
    load.power = dot(load.force, wall_velocity);
  }
}

}  // namespace pdem
