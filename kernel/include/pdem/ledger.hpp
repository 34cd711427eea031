// SPDX-License-Identifier: MIT
#pragma once
// The energy ledger of docs/physics.md, The energy ledger, for everything the kernel owns
// (the grains and their contacts). Stored energies describe the current state;
// transfers are integrated over time since the ledger's baseline.

namespace pdem {

struct EnergyLedger {
  // Stored energy now, J.
  double kinetic_translational = 0.0;  // sum 1/2 m v^2
  double kinetic_rotational = 0.0;     // sum 1/2 I w^2
  double gravitational = 0.0;          // g sum m z
  double contact_elastic = 0.0;        // sum over contacts (2/5) k_n a^{5/2}
  // Integrated since the baseline, J.
  double collision_grain = 0.0;  // D_coll, grain-grain contacts (>= 0)
  double collision_wall = 0.0;   // D_coll, grain-wall contacts (>= 0)
  double friction_grain = 0.0;   // D_fric, grain-grain contacts (>= 0)
  double friction_wall = 0.0;    // D_fric, grain-wall contacts (>= 0)
  double wall_work = 0.0;        // work done by the moving walls on the grains
  // Stored energy at the baseline, J.
  double baseline_stored = 0.0;

  double stored() const { return kinetic_translational + kinetic_rotational + gravitational + contact_elastic; }
  double dissipated() const { return collision_grain + collision_wall + friction_grain + friction_wall; }
  // Integration error: change of stored energy minus the net energy that came in.
  double residual() const { return (stored() - baseline_stored) - (wall_work - dissipated()); }
  // Energy that flowed through the ledger's transfer channels, the scale for the residual.
  double throughput() const { return (wall_work >= 0 ? wall_work : -wall_work) + dissipated(); }
};

}  // namespace pdem
