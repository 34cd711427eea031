// SPDX-License-Identifier: MIT
#pragma once
// The pass of a velocity-Verlet step, chosen once per System for its
// instruction set and the features its scene uses. In order, per grain:
//
//   drift (optional): x += dt (v + dt/2 a), v += dt a (the prediction the
//                     forces at t + dt see), spin likewise;
//   forces:           the contact forces at the new positions;
//   kick (optional):  v += dt/2 (a(t + dt) - a(t)), and the ledger's sums
//                     (below);
//   list criterion:   where the next drift by dt will take each grain.
//
// The ledger books each transfer channel as the trapezoid of its force along
// the step's displacement, W = (F(t) + F(t + dt))/2 . dx with
// dx = dt (v(t) + dt/2 a(t)); over a velocity-Verlet step the channels then add
// up to the kinetic-energy change up to a term m dt^2/8 (a(t+dt)^2 - a(t)^2)
// that telescopes, so the residual is the integrator's own error in the
// elastic energy. The pass returns, per channel, F(t+dt) . dx/dt (`back`) and
// the F(t+dt) . v(t+dt) and F(t+dt) . a(t+dt) that make the F half of the
// next step's work; no per-grain channel storage is needed.
//
// The neighbour list holds while every grain stays within skin/2 of where it
// was at the build, once a translation c common to all grains is taken off:
// a pair's separation changes by at most |d_i - c| + |d_j - c| for any c. The
// pass computes, for the drift that will follow it, max |d_i - c|^2 with c
// the midpoint of the previous displacements' range per axis (`shift`; unlike
// a mean it does not depend on the order of a sum, hence not on the thread
// count), and the new midpoint: a bed that moves as a block, as a damper's
// does, keeps its list. The System rebuilds the list before a drift that
// would break it.

#include <cstdint>

#include "pdem/boundaries.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/force_evaluation.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"
#include "pdem/system.hpp"
#include "pdem/walls_now.hpp"

namespace pdem {

struct KernelInput {
  ContactParameters law;
  double largest_radius;  // of any grain
  double overlap_limit;   // SystemConfig::max_overlap_fraction
  const WallNow* walls;  // now (with the drift: at the end of the step)
  int wall_count;
  PeriodsNow periods;
  double gravity;
  double dt;            // the step; also the next step's, for the list criterion
  bool drift, kick;     // see above; without both, the forces at the current state
  Vec3<double> shift;   // c, for the list criterion
  int threads;
};

struct ChannelSums {
  ChannelWork back, velocity, acceleration;  // F . dx/dt, F . v, F . a per channel
};

struct PassReport {
  ChannelSums sums;
  double next_displacement_squared;  // max |d_i - shift|^2 after the next drift by dt
  Vec3<double> next_shift;           // the midpoint of the d_i's range then, per axis
  std::int64_t first_outside;        // with the drift: a grain behind a wall after it (or not finite), or -1
};

// One coordinate after the drift, x + dt (v + dt/2 a): the expressions of
// every pass (the vector ones spell them out), so that the list criterion's
// prediction and the drift agree (to the last bit where the compiler
// contracts neither into FMAs, within the System's margin where it does).
inline double drifted(double x, double v, double a, double dt) { return x + dt * (v + 0.5 * dt * a); }

// Per axis, the midpoint of [low, high]; zero for an empty range (no grains).
inline Vec3<double> midrange(const double (&low)[3], const double (&high)[3]) {
  if (!(low[0] <= high[0])) return {0.0, 0.0, 0.0};
  return {0.5 * (low[0] + high[0]), 0.5 * (low[1] + high[1]), 0.5 * (low[2] + high[2])};
}

// The scalar instance for the features in use; with all of them on, the
// general (reference) kernel.
StepPass select_scalar_pass(bool damping, bool tangential, bool ledger);

// The pass for an instruction set (automatic: the widest available; throws
// pdem::Error if the processor lacks it) and for this law: with specialize,
// no damping term when gamma_n = 0 and no tangential force (nor rotation) when
// gamma_t or mu is 0; without, the general instance that computes every term.
StepPass select_step_pass(const ContactParameters& law, bool ledger, bool specialize, InstructionSet set);

// The drift alone, for every grain (spins too: without torques they stay as they are).
void drift_all(double dt, double gravity, ParticleArrays& p);

// The first slot whose grain's centre is behind a wall (or not finite), or -1.
std::int64_t first_outside(const WallNow* walls, int wall_count, const ParticleArrays& p);

}  // namespace pdem
