// SPDX-License-Identifier: MIT
// The paper's contact law for pdem's LAMMPS styles: pdem's own expressions
// (kernel/include/pdem/contact_law.hpp) applied to one contact, with the
// dissipation rates of pdem's ledger accounts. Shared by pair pdem and fix
// wall/pdem; parsed from the pair style's arguments.
#ifndef PDEM_LAMMPS_CONTACT_H
#define PDEM_LAMMPS_CONTACT_H

#include "pdem/contact_law.hpp"

namespace pdem_lammps {

struct ContactResult {
  double force[3];       // on the grain the normal points to: F_n n + F_t
  double torque_lever[3];  // -n x F_t: the torque on a grain is its arm times this
  double elastic_energy;   // (2/5) k_n a^{5/2}
  double collision_power;  // (F_n - F_el) da/dt, W
  double friction_power;   // -F_t . v_t, W
};

// Overlap a > 0, unit normal n towards the grain, contact-point velocity v_c
// of the grain relative to the other body.
inline ContactResult contact(const pdem::ContactParameters& law, double a, const double n[3], const double v_c[3]) {
  const pdem::Vec3<double> normal{n[0], n[1], n[2]}, velocity{v_c[0], v_c[1], v_c[2]};
  const pdem::ContactResponse<double> c = pdem::contact_response<double>(law, a, normal, velocity);
  const pdem::Vec3<double> total = c.normal_force * normal + c.tangential_force;
  const pdem::Vec3<double> lever = -cross(normal, c.tangential_force);
  const pdem::Vec3<double> tangential_velocity = velocity - dot(velocity, normal) * normal;
  return {{total.x, total.y, total.z},
          {lever.x, lever.y, lever.z},
          c.elastic_energy,
          (c.normal_force - c.elastic_force) * c.approach_speed,
          -dot(c.tangential_force, tangential_velocity)};
}

}  // namespace pdem_lammps

#endif
