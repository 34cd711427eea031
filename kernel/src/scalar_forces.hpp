#pragma once
// The scalar reference force loop: every contact force, torque and ledger rate,
// written for clarity. Fast paths are tested against it.

#include "pdem/box.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"

namespace pdem {

// Overwrites particles.f* and particles.t* with the contact forces and torques
// at the current positions and velocities; the box floor is at floor_z moving
// at floor_vz.
void evaluate_forces_scalar(const ContactParameters& law, const BoxGeometry& box, double floor_z, double floor_vz,
                            const NeighborList& neighbors, ParticleArrays& particles, ForceEvaluation& result);

}  // namespace pdem
