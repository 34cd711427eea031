#pragma once
// The two particle passes of a velocity-Verlet step, each chosen once per
// System for its instruction set and the features its scene uses:
//
//   drift:          x += dt (v + dt/2 a), v += dt a (the prediction the forces
//                   at t + dt see), spin likewise;
//   force and kick: the contact forces at the new positions, and in the same
//                   pass over each grain v += dt/2 (a(t + dt) - a(t)) and the
//                   ledger's sums (below).
//
// The ledger books each transfer channel as the trapezoid of its force along
// the step's displacement, W = (F(t) + F(t + dt))/2 . dx with
// dx = dt (v(t) + dt/2 a(t)); over a velocity-Verlet step the channels then add
// up to the kinetic-energy change up to a term m dt^2/8 (a(t+dt)^2 - a(t)^2)
// that telescopes, so the residual is the integrator's own error in the
// elastic energy. The force-and-kick pass returns, per channel, F(t+dt) . dx/dt
// (`back`) and the F(t+dt) . v(t+dt) and F(t+dt) . a(t+dt) that make the F half
// of the next step's work; no per-grain channel storage is needed.

#include <cstdint>

#include "pdem/box.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"
#include "pdem/system.hpp"

namespace pdem {

struct KernelInput {
  ContactParameters law;
  double largest_radius;  // of any grain
  double overlap_limit;   // SystemConfig::max_overlap_fraction
  BoxGeometry box;
  double floor_z, floor_vz;  // the floor now
  double gravity;
  double dt;   // with kick: the step whose second half-kick this pass makes
  bool kick;   // false: forces and ledger sums at the current state only
  int threads;
};

struct ChannelSums {
  ChannelWork back, velocity, acceleration;  // F . dx/dt, F . v, F . a per channel
};

struct DriftInput {
  BoxGeometry box;
  double floor_z_end;  // the floor at the end of the step
  double gravity;
  double dt;
  Vec3<double> shift;  // the common translation displacements are measured from (below)
  int threads;
};

// Displacements are box-frame moves since the last neighbour-list build. A
// pair's separation changes by at most |d_i - c| + |d_j - c| for any common
// vector c, so the list's criterion takes c = `shift`, the mean displacement
// at the previous step: a bed that moves as a block, as a damper's does, then
// keeps its list.
struct DriftReport {
  double largest_displacement_squared;  // max |d_i - shift|^2
  Vec3<double> mean_displacement;       // the mean d_i, the next step's shift
  std::int64_t first_outside;           // a grain outside the box (or not finite), or -1
};

// The scalar instance for the features in use; with all of them on, the
// general (reference) kernel.
StepKernels select_scalar_kernels(bool damping, bool tangential, bool ledger);

// The kernels for an instruction set (automatic: the widest available; throws
// pdem::Error if the processor lacks it) and for this law: with specialize,
// no damping term when gamma_n = 0 and no tangential force (nor rotation) when
// gamma_t or mu is 0; without, the general instance that computes every term.
StepKernels select_step_kernels(const ContactParameters& law, bool ledger, bool specialize, InstructionSet set);

}  // namespace pdem
