#pragma once
// The particle loops of a velocity-Verlet step, each one fused pass over the
// structure-of-arrays data (written so that the compiler vectorises them),
// specialised on rotation (none without tangential forces) and the ledger,
// threaded over grains for large systems (threading.hpp).

#include <cstdint>

#include "pdem/box.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"
#include "pdem/system.hpp"

namespace pdem {

struct DriftReport {
  double largest_displacement_squared;  // box frame, since the last neighbour-list build
  std::int64_t first_outside;           // a grain outside the box (or not finite), or -1
};

// x += dt (v + dt/2 a), v += dt a (the prediction the forces at t + dt use),
// the same for spin; measures how far grains moved since the last build and
// whether all are inside the box with its floor at floor_z_end.
template <bool Rotation>
DriftReport drift(ParticleArrays& p, double dt, double gravity, const BoxGeometry& box, double floor_z_end,
                  const NeighborList& neighbors, int threads);


// PendingWork (system.hpp): each channel's force (and torque) at the latest
// evaluation dotted with the grains' velocity and acceleration (spin and
// angular acceleration), summed: the half of the next step's work that
// belongs to these forces.

// v(t + dt) = predicted + dt/2 (a(t + dt) - a(t)), the same for spin. With the
// ledger, returns each channel's work over the step, booked as the trapezoid
// of its force along the step's displacement: over a velocity-Verlet step the
// channels then add up to the kinetic-energy change up to a term
// m dt^2/8 (a(t+dt)^2 - a(t)^2) that telescopes over the run, so the residual
// is the integrator's error in the elastic energy alone. `pending` carries
// the F(t) half from the previous step and is replaced by the F(t + dt) half.
template <bool Rotation, bool Ledger>
ChannelWork kick(ParticleArrays& p, double dt, double gravity, int threads, PendingWork& pending);

// The pending half at the current state (at the ledger's baseline).
template <bool Rotation>
PendingWork pending_work(ParticleArrays& p, double gravity, int threads);

}  // namespace pdem
