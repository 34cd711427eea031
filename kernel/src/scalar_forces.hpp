#pragma once
// The scalar force loop over the full neighbour list and the walls: contact
// forces, torques and the ledger's channel forces, as one template over the
// features a scene may not need. The instance with every feature on is the
// general (reference) kernel; the specialised ones are tested against it.

#include "pdem/box.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"

namespace pdem {

// Overwrites particles.f* (and, with a tangential force, particles.t*) with
// the contact forces and torques at the current positions and velocities; the
// box floor is at floor_z moving at floor_vz.
using ForceKernel = void (*)(const ContactParameters& law, const BoxGeometry& box, double floor_z, double floor_vz,
                             const NeighborList& neighbors, ParticleArrays& particles, ForceEvaluation& result,
                             int threads);

// The scalar instance for the features in use; with all of them, the general
// (reference) kernel.
ForceKernel select_scalar_kernel(bool damping, bool tangential, bool ledger);

// The kernel for an instruction set (automatic: the widest available; throws
// pdem::Error if the processor lacks it) and for this law: with specialize,
// no damping term when gamma_n = 0 and no tangential force when gamma_t or mu
// is 0; without, the general instance that computes every term.
ForceKernel select_force_kernel(const ContactParameters& law, bool ledger, bool specialize, InstructionSet set);

}  // namespace pdem
