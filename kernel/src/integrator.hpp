#pragma once
// The particle loops of a velocity-Verlet step, each one fused pass over the
// structure-of-arrays data (written so that the compiler vectorises them),
// specialised on rotation (none without tangential forces) and the ledger,
// threaded over grains for large systems (threading.hpp).

#include <cstdint>

#include "pdem/box.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"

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

// Per-step works of the ledger channels on the grains, J (PHYSICS.md section 4).
struct ChannelWork {
  double collision_grain = 0, friction_grain = 0, collision_wall = 0, friction_wall = 0;
};

// v(t + dt) = predicted + dt/2 (a(t + dt) - a(t)), the same for spin; with
// the ledger, returns each channel's work over the step (see System::step).
template <bool Rotation, bool Ledger>
ChannelWork kick(ParticleArrays& p, double dt, double gravity, int threads);

}  // namespace pdem
