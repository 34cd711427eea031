// SPDX-License-Identifier: MIT
#pragma once
// The vector pass of a step, one lane per grain. It walks the neighbour
// list's groups (neighbor_list.hpp): the grains of a group are loaded
// contiguously, and row s of the group gives each lane its s-th neighbour.
// The distance tests read the neighbours' positions and radii from packed
// records, one 32-byte record (x, y, z, r) per slot, loaded whole and
// transposed in registers instead of gathered from the structure-of-arrays:
// gathers are slow on some processors (Zen 4), loads are fast on all. The
// pass writes the records itself as it drifts the grains (or, without a
// drift, first). Only rows that touch gather the velocities and spins.
// Lanes past their grain's neighbour count, and non-contacts, are masked off
// (with AVX-512, contact rows that touch in disjoint lanes are merged first).
// Along a periodic axis a separation is its minimum image. The contact law
// is contact_law.hpp, the same expressions as the scalar kernel. Then, still
// in registers, the walls, the half-kick, the ledger's sums and the list
// criterion for the next drift: no sum across lanes until the end of a
// thread's range.
//
// With the drift, a large system's pass drifts the groups just ahead of the
// forces (up to the list's lookahead), so that each grain's state passes
// through the cache once a step; a small one drifts everything first. With
// several threads, each first drifts the ends of its range that the
// neighbouring ranges read, and waits for the others at a barrier.
//
// Included by one translation unit per instruction set, compiled for it. So
// that no function compiled for a wider instruction set can stand in for a
// shared one at link time, this code sees plain pointers and numbers only
// (GroupArrays, VectorInput) and calls only templates instantiated for its
// own vector type, that type's inline functions, and the OpenMP runtime.

#include <cstdint>
#include <type_traits>

#include "merged_contact_row.hpp"
#include "pdem/boundaries.hpp"
#include "pdem/contact_law.hpp"
#include "pdem/walls_now.hpp"
#include "threading.hpp"

namespace pdem {

struct GroupArrays {
  std::int64_t count;   // grains
  std::int64_t groups;  // ceil(count / group width)
  int group_width;
  const std::int32_t *counts, *group_offsets, *group_rows, *entries;
  const double *reference_x, *reference_y, *reference_z;
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  double *vx_kicked, *vy_kicked, *vz_kicked, *wx_kicked, *wy_kicked, *wz_kicked;  // written by the kick
  const double *radius, *inv_mass, *inv_inertia;
  double *fx, *fy, *fz, *tx, *ty, *tz;
  double* records;  // x, y, z, r of slot i at records[4 i .. 4 i + 3] (ParticleArrays::position_records)
};

// Writes the records of the grains of a group's vector at slot i from its
// positions and radii, the valid lanes only.
template <class Real>
void store_records(const GroupArrays& a, std::int64_t i, Real x, Real y, Real z, Real r) {
  if (a.count - i >= Real::width) {
    Real::store_records(a.records + 4 * i, x, y, z, r);
    return;
  }
  double lanes[4][Real::width];
  x.store(lanes[0]), y.store(lanes[1]), z.store(lanes[2]), r.store(lanes[3]);
  for (std::int64_t k = 0; k < a.count - i; ++k)
    for (int c = 0; c < 4; ++c) a.records[4 * (i + k) + c] = lanes[c][k];
}

struct VectorInput {
  ContactParameters law;  // read as data only: its member functions are not this code's to call
  double arm_fraction;    // law.arm_overlap_fraction()
  double overlap_limit;   // the guard's largest overlap, as a fraction of the smaller radius
  double largest_radius;
  const WallNow* walls;  // at the pass's instant
  int wall_count;        // at most max_walls
  PeriodsNow periods;
  double gravity, dt;
  double shift_x, shift_y, shift_z;  // the common translation of the list criterion (step_kernels.hpp)
  std::int64_t lookahead_groups;     // NeighborList::lookahead_groups()
  std::int64_t drift_ahead_window_grains;  // the farthest lookahead, in grains, at which to drift ahead
  bool drift, kick;
  int threads;
};

// What a pass adds up over the grains.
struct VectorTotals {
  double contact_energy;
  // Per wall: the force of the grains on it; and, on the grains, the
  // collisional part of the normal force (along the normal) and the
  // frictional force (ForceEvaluation; with the ledger only).
  double wall_force[max_walls][3], wall_collision_normal[max_walls], wall_friction[max_walls][3];
  // Per wall, after a step: the onset impulse of young contacts on the wall,
  // and its collisional part along the normal and frictional part on the
  // grains (with the ledger only).
  double wall_onset_impulse[max_walls][3], wall_onset_collision[max_walls], wall_onset_friction[max_walls][3];
  // Ledger sums: [back, velocity, acceleration][collision grain, friction grain, collision wall, friction wall].
  double channel[3][4];
  // The grain whose overlap exceeds overlap_limit by most (a - limit min(R_i, R_j)),
  // the first slot on ties, and that excess; -1 when no overlap exceeds it.
  double largest_excess;
  std::int64_t excess_slot;
  // The list criterion after the next drift: max |d_i - shift|^2 and the range of d_i per axis.
  double next_displacement_squared;
  double next_displacement_low[3], next_displacement_high[3];
  std::int64_t outside;  // with the drift: grains behind a wall after it (or not finite)
  std::int64_t law_evaluations, law_contacts;  // ContactLawCounts
};

// Drifting just ahead of the forces pays from drift_ahead_from_grains grains
// on: below, the state stays in the cache between a drift-first loop and the
// forces, and drifting ahead cost more than it saved (damper 0.93x,
// perf/results/fused-pass-*.md); tests/test_threads.cpp runs 9000 grains to
// cover drifting ahead, so keep this below that. And it pays while the
// lookahead's grains stay in the second-level cache: at most
// VectorInput::drift_ahead_window_grains grains ahead, the cache's size over
// 256 bytes (dispatch.cpp). On the Intel Xeon of the first measurements
// (2 MB, a window of 8192 grains) the dense bed at N = 1e5, whose list
// reaches 4424 grains ahead, went from 3.57 to 3.37 ms (5 alternating
// rounds, perf/results/drift-ahead-window-*.md); on the AMD EPYC (Zen 4,
// 1 MB: 4096 grains) the same bed drifts first, 4.34 against 4.73 ms with
// the Intel window (docs/performance.md). Beyond, the drifted grains leave
// the cache before their forces are evaluated, and the two interleaved
// streams measured slower (the bed at N = 1e6, a lookahead of 2e4 grains:
// 90 against 50 ns per particle-step).
inline constexpr std::int64_t drift_ahead_from_grains = 8192;

// The neighbour list's group width (NeighborList::group_width; dispatch.cpp
// checks that they agree).
inline constexpr int group_width = 8;

// The grains of a group, as the loops over its vectors see them. Where a
// group is one vector (AVX-512) the bound is a compile-time constant and the
// loop vanishes, in a pass that spills (grains in free flight at N = 256:
// 1.43 against 1.67 us a step; the damper 1.00x to 1.06x). With AVX2's two
// vectors a group the constant was not shown to pay (the bed's timings were
// within this machine's noise), so there the bound stays the list's
// (perf/results/free-flight-cost-20261213.md).
template <class Real>
int group_span(const GroupArrays& a) {
  return Real::width == group_width ? group_width : a.group_width;
}

// x += dt (v + dt/2 a), v += dt a, spin likewise, for the grains of group g;
// lanes past the last grain stay zero. (The forces that follow check that
// each grain stays in front of the walls.)
template <class Real, bool Rotation>
struct Drift {
  Real dt, half_dt, gravity, zero;
  explicit Drift(const VectorInput& in) : dt(in.dt), half_dt(0.5 * in.dt), gravity(in.gravity), zero(0.0) {}

  void group(const GroupArrays& a, std::int64_t g) const {
    const int span = group_span<Real>(a);
    for (int part = 0; part < span; part += Real::width) {
      const std::int64_t i = g * span + part;
      if (i >= a.count) break;
      const auto valid = Real::first(a.count - i < Real::width ? static_cast<int>(a.count - i) : Real::width);
      const Real inv_mass = Real::load(a.inv_mass + i);
      const Real ax = Real::load(a.fx + i) * inv_mass, ay = Real::load(a.fy + i) * inv_mass;
      const Real az = Real::load(a.fz + i) * inv_mass - gravity;
      const Real vx = Real::load(a.vx + i), vy = Real::load(a.vy + i), vz = Real::load(a.vz + i);
      const Real x = select(valid, Real::load(a.x + i) + dt * (vx + half_dt * ax), zero);
      const Real y = select(valid, Real::load(a.y + i) + dt * (vy + half_dt * ay), zero);
      const Real z = select(valid, Real::load(a.z + i) + dt * (vz + half_dt * az), zero);
      x.store(a.x + i), y.store(a.y + i), z.store(a.z + i);
      store_records(a, i, x, y, z, Real::load(a.radius + i));
      select(valid, vx + dt * ax, zero).store(a.vx + i);
      select(valid, vy + dt * ay, zero).store(a.vy + i);
      select(valid, vz + dt * az, zero).store(a.vz + i);
      if constexpr (Rotation) {
        const Real inv_inertia = Real::load(a.inv_inertia + i);  // zero past the last grain
        (Real::load(a.wx + i) + dt * Real::load(a.tx + i) * inv_inertia).store(a.wx + i);
        (Real::load(a.wy + i) + dt * Real::load(a.ty + i) * inv_inertia).store(a.wy + i);
        (Real::load(a.wz + i) + dt * Real::load(a.tz + i) * inv_inertia).store(a.wz + i);
      }
    }
  }
};

// The onset impulses of a vector of grains' young contacts (contact_law.hpp),
// summed in memory, not in registers, by functions out of line: few grains
// have a young contact in a step, and with seven more vectors of three live
// across the rows loop the dense bed, which has none, slowed 0.75x. Out of
// line, the rows loop keeps only the test for a young contact, which still
// costs the bed 0.89x (perf/results/onset-correction-cost-20261218.md). A
// sum is stored by its first term, so nothing is zeroed.
template <class Real>
struct OnsetSums {
  enum Sum { total, torque, collision, friction, grain_torque, wall_collision, wall_friction, kinds };
  double lanes[kinds][3][Real::width];
  unsigned present = 0;  // bit k: sum k has a term

  bool any() const { return present != 0; }
  void add(Sum sum, const Vec3<Real>& value) {
    const unsigned bit = 1u << sum;
    Vec3<Real> total = value;
    if (present & bit) total = total + (*this)[sum];
    present |= bit;
    total.x.store(lanes[sum][0]), total.y.store(lanes[sum][1]), total.z.store(lanes[sum][2]);
  }
  Vec3<Real> operator[](Sum sum) const {
    if (!(present & (1u << sum))) return {Real(0.0), Real(0.0), Real(0.0)};
    return {Real::load(lanes[sum][0]), Real::load(lanes[sum][1]), Real::load(lanes[sum][2])};
  }

  // The young lanes of a row of grain-grain contacts: normal n towards the
  // grain, arm its torque arm.
  template <bool Tangential, bool Ledger, class Mask>
  __attribute__((noinline)) void add_pairs(const ContactParameters& law, const Mask& young,
                                           const ContactResponse<Real>& c, const Real& overlap, double dt,
                                           const Vec3<Real>& n, const Real& arm) {
    const OnsetImpulse<Real> j = onset_impulse(law, young, c, overlap, dt);
    Vec3<Real> impulse = j.normal * n;
    if constexpr (Ledger) add(collision, j.collisional * n);
    if constexpr (Tangential) {
      const Real zero(0.0);
      const Vec3<Real> tangential{select(young, j.tangential_fraction * c.tangential_force.x, zero),
                                  select(young, j.tangential_fraction * c.tangential_force.y, zero),
                                  select(young, j.tangential_fraction * c.tangential_force.z, zero)};
      const Vec3<Real> spin = -(arm * cross(n, tangential));
      impulse = impulse + tangential;
      add(torque, spin);
      if constexpr (Ledger) {
        add(friction, tangential);
        add(grain_torque, spin);
      }
    }
    add(total, impulse);
  }

  // The young lanes of a wall's contacts (tangential: their tangential
  // force), and that wall's sums of the impulses on it and of their
  // collisional (along n) and frictional parts on the grains.
  template <bool Tangential, bool Ledger, class Mask>
  __attribute__((noinline)) void add_wall(const ContactParameters& law, const Mask& young,
                                          const ContactResponse<Real>& c, const Real& overlap, double dt,
                                          const Vec3<Real>& n, const Real& arm, const Vec3<Real>& tangential,
                                          Real (&on_wall)[3], Real& wall_collision_part, Real (&wall_friction_part)[3]) {
    const OnsetImpulse<Real> j = onset_impulse(law, young, c, overlap, dt);
    Vec3<Real> impulse = j.normal * n;
    Vec3<Real> tangential_impulse{Real(0.0), Real(0.0), Real(0.0)};
    if constexpr (Tangential) {
      tangential_impulse = j.tangential_fraction * tangential;
      impulse = impulse + tangential_impulse;
      add(torque, -(arm * cross(n, tangential_impulse)));
    }
    add(total, impulse);
    on_wall[0] = on_wall[0] - impulse.x, on_wall[1] = on_wall[1] - impulse.y, on_wall[2] = on_wall[2] - impulse.z;
    if constexpr (Ledger) {
      add(wall_collision, j.collisional * n);
      add(wall_friction, tangential_impulse);
      wall_collision_part = wall_collision_part + j.collisional;
      wall_friction_part[0] = wall_friction_part[0] + tangential_impulse.x;
      wall_friction_part[1] = wall_friction_part[1] + tangential_impulse.y;
      wall_friction_part[2] = wall_friction_part[2] + tangential_impulse.z;
    }
  }
};

template <class Real, bool NormalDamping, bool Tangential, bool Ledger>
VectorTotals step_pass_simd(const VectorInput& in, const GroupArrays& arrays) {
  using V = Vec3<Real>;
  constexpr int width = Real::width;

  // Drift just ahead of the forces only where it pays (above).
  const bool drift_ahead = in.drift && arrays.count >= drift_ahead_from_grains &&
                           in.lookahead_groups * arrays.group_width <= in.drift_ahead_window_grains;
  if (!in.drift)  // the records of the grains where they are
    over_group_ranges<int>(
        arrays.groups, arrays.count, in.threads,
        [&](std::int64_t first_group, std::int64_t last_group) {
          const GroupArrays a = arrays;
          const int span = group_span<Real>(a);
          for (std::int64_t i = first_group * span; i < last_group * span && i < a.count; i += Real::width)
            store_records(a, i, Real::load(a.x + i), Real::load(a.y + i), Real::load(a.z + i), Real::load(a.radius + i));
          return 0;
        },
        [](int, int) { return 0; });
  if (in.drift && !drift_ahead)
    over_group_ranges<int>(
        arrays.groups, arrays.count, in.threads,
        [&](std::int64_t first_group, std::int64_t last_group) {
          const GroupArrays a = arrays;  // a local copy, as below
          const Drift<Real, Tangential> drift(in);
          for (std::int64_t g = first_group; g < last_group; ++g) drift.group(a, g);
          return 0;
        },
        [](int, int) { return 0; });

  auto range = [&](std::int64_t first_group, std::int64_t last_group) {
    // Local copies of the inputs and constants: the compiler then knows that
    // the stores below leave them alone, and keeps them in registers.
    const GroupArrays a = arrays;
    const Drift<Real, Tangential> drift(in);
    std::int64_t drifted = first_group;  // groups [first_group, drifted) have moved
    std::int64_t drift_end = last_group;              // and, with threads, from drift_end on
    // In a team of threads (asked of the runtime, so that this and the
    // barrier hold whoever split the groups): a range's forces read grains up
    // to lookahead_groups beyond either end (the pairs are listed both ways),
    // so the first and last lookahead_groups of a range that border another
    // range are read by it. Every thread drifts those before any evaluates a
    // force.
    if (drift_ahead && omp_get_num_threads() > 1) {
      if (first_group > 0)
        drifted = first_group + in.lookahead_groups < last_group ? first_group + in.lookahead_groups : last_group;
      if (last_group < a.groups)
        drift_end = last_group - in.lookahead_groups > drifted ? last_group - in.lookahead_groups : drifted;
      for (std::int64_t g = first_group; g < drifted; ++g) drift.group(a, g);
      for (std::int64_t g = drift_end; g < last_group; ++g) drift.group(a, g);
#pragma omp barrier
    }
    const Real dt(in.dt), shift_x(in.shift_x), shift_y(in.shift_y), shift_z(in.shift_z);
    // A builtin, not std::numeric_limits: an unoptimised build emits that
    // inline function as a weak symbol the linker could take from this
    // AVX object for every caller (tests/check_isa_symbols.sh).
    const Real infinity(__builtin_huge_val());
    Real farthest(0.0), low_x = infinity, low_y = infinity, low_z = infinity;
    Real high_x = -infinity, high_y = -infinity, high_z = -infinity;
    const ContactParameters law = in.law;
    const Real zero(0.0), one(1.0), half_dt(0.5 * in.dt), gravity(in.gravity);
    const Real arm_fraction(in.arm_fraction), wall_arm_fraction(2.0 * in.arm_fraction), overlap_limit(in.overlap_limit);
    const Real largest_radius(in.largest_radius);
    const int wall_count = in.wall_count;
    WallNow walls[max_walls];
    for (int w = 0; w < wall_count; ++w) walls[w] = in.walls[w];
    const PeriodsNow periods = in.periods;
    // Per axis, the planes of the innermost walls normal to it (the largest
    // offset of those along +e_k, the smallest position of those along
    // -e_k; -inf and inf where there are none), and the other walls.
    Real axis_low[3] = {-infinity, -infinity, -infinity}, axis_high[3] = {infinity, infinity, infinity};
    int oblique[max_walls], oblique_count = 0;
    {
      double low[3] = {-__builtin_huge_val(), -__builtin_huge_val(), -__builtin_huge_val()};
      double high[3] = {__builtin_huge_val(), __builtin_huge_val(), __builtin_huge_val()};
      for (int w = 0; w < wall_count; ++w) {
        const int axis = walls[w].axis;
        if (axis < 0)
          oblique[oblique_count++] = w;
        else if (walls[w].normal[axis] > 0.0)
          low[axis] = walls[w].offset > low[axis] ? walls[w].offset : low[axis];
        else
          high[axis] = -walls[w].offset < high[axis] ? -walls[w].offset : high[axis];
      }
      for (int k = 0; k < 3; ++k) axis_low[k] = Real(low[k]), axis_high[k] = Real(high[k]);
    }
    const Real largest_coordinate(__DBL_MAX__);
    const bool kick = in.kick, check_outside = in.drift;
    // The impulse where a contact starts (contact_law.hpp): with a kick, and
    // only where there is a collisional force, whose sqrt onset it corrects.
    const bool onset = NormalDamping && kick && law.onset_correction && law.gamma_n > 0.0;
    const double onset_dt = in.dt;  // a local copy, as those above, for the rows loop
    const Real two_over_dt(2.0 / in.dt);
    Real energy = zero;
    Real wall_force[max_walls][3], wall_collision_normal[max_walls], wall_friction[max_walls][3];
    Real wall_onset_impulse[max_walls][3], wall_onset_collision[max_walls], wall_onset_friction[max_walls][3];
    for (int w = 0; w < wall_count; ++w) {
      wall_collision_normal[w] = wall_onset_collision[w] = zero;
      for (int k = 0; k < 3; ++k)
        wall_force[w][k] = wall_friction[w][k] = wall_onset_impulse[w][k] = wall_onset_friction[w][k] = zero;
    }
    std::int64_t outside = 0;
    Real channel[3][4];
    for (auto& kind : channel) kind[0] = kind[1] = kind[2] = kind[3] = zero;
    Real worst = zero, worst_slot(-1.0);
    std::int64_t law_evaluations = 0, law_contacts = 0;
    const int span = group_span<Real>(a);
    for (std::int64_t g = first_group; g < last_group; ++g) {
      if (drift_ahead) {
        const std::int64_t needed = g + in.lookahead_groups + 1 < drift_end ? g + in.lookahead_groups + 1 : drift_end;
        for (; drifted < needed; ++drifted) drift.group(a, drifted);
      }
      for (int part = 0; part < span; part += width) {
        const std::int64_t base = g * span + part;
        if (base >= a.count) break;
        const auto valid = Real::first(a.count - base < width ? static_cast<int>(a.count - base) : width);
        const V ri{Real::load(a.x + base), Real::load(a.y + base), Real::load(a.z + base)};
        const V vi{Real::load(a.vx + base), Real::load(a.vy + base), Real::load(a.vz + base)};
        V wi{zero, zero, zero};
        if constexpr (Tangential) wi = V{Real::load(a.wx + base), Real::load(a.wy + base), Real::load(a.wz + base)};
        const Real radius_i = Real::load(a.radius + base);
        const Real neighbours = Real::load_int32(a.counts + base);
        const Real reach = radius_i + largest_radius;
        const Real reach_squared = reach * reach;
        V force{zero, zero, zero}, grain_torque{zero, zero, zero}, collision{zero, zero, zero},
            friction{zero, zero, zero};
        // The onset impulses of young contacts: in all, their torque, and the
        // collisional and frictional parts (and torque) of those from grains and from walls.
        using Onset = OnsetSums<Real>;
        Onset onset_sums;
        Real excess = zero;
        bool in_contact = false;  // any lane, with a grain or a wall

        // With AVX-512, contact rows whose touching lanes are disjoint are
        // merged in registers into one row for the law, which then runs once
        // for several of them (dense bed: 1.18x to 1.22x, perf/results/
        // merged-contact-rows-*.md; the damper unchanged). The merged row
        // never holds two contacts in one lane, so each lane still adds its
        // forces in the list's order, and the result is the same as row by row. The merged
        // row waits until a row collides with it; a pass past the last row
        // flushes it, so that the law is written, and compiled, once.
        // (With AVX2's sixteen registers the merged row cost more than it saved:
        // dense bed 0.91x in a probe of 3 alternating rounds.)
        constexpr bool merge = Real::merges_contact_rows;
        const std::int32_t* row = a.entries + a.group_offsets[g] + part;
        const std::int32_t rows = a.group_rows[g];
        MergedContactRow<Real> merged;
        // The rows' loop is compiled twice, with and without periods, so
        // that the minimum image's registers cost the damper nothing (with a
        // uniform branch inside the loop, the damper's profile showed the
        // grain's position reloaded from the stack in every row).
        auto contact_rows = [&](auto periodic) __attribute__((always_inline)) {
          for (std::int32_t s = 0; s < rows || (merge && s == rows && any(merged.lanes)); ++s, row += span) {
            const bool last = merge && s == rows;
            auto touching = Real::first(0);
            typename Real::Index index{};  // j's slots
            V separation{zero, zero, zero};
            Real distance_squared = zero, radius_j = zero;
            if (!last) {
              V rj;
              Real::load_records(a.records, row, rj.x, rj.y, rj.z, radius_j);
              separation = ri - rj;
              if constexpr (decltype(periodic)::value) {  // the minimum image, as walls_now.hpp's minimum_image
                separation.x = separation.x - Real(periods.length[0]) *
                                                  nearest_integer(separation.x * Real(periods.inverse_length[0]));
                separation.y = separation.y - Real(periods.length[1]) *
                                                  nearest_integer(separation.y * Real(periods.inverse_length[1]));
                separation.z = separation.z - Real(periods.length[2]) *
                                                  nearest_integer(separation.z * Real(periods.inverse_length[2]));
              }
              distance_squared = dot(separation, separation);
              // Most rows hold no contact: the largest radius rules them out cheaply.
              const auto near = (Real(static_cast<double>(s)) < neighbours) & (distance_squared < reach_squared);
              if (none(near)) continue;
              const Real contact_distance = radius_i + radius_j;
              touching = near & (distance_squared < contact_distance * contact_distance);
              if (none(touching)) continue;
            }
            if constexpr (merge) {
              if (!last && none(merged.lanes & touching)) {
                merged.take(touching, Real::Index::load(row), separation, distance_squared, radius_j);
                continue;
              }
              // The law takes the merged row; this one starts the next.
              merged.exchange(touching, index, separation, distance_squared, radius_j,
                              last ? typename Real::Index{} : Real::Index::load(row));
            } else {
              index = row;
            }
            in_contact = true;
            ++law_evaluations, law_contacts += count(touching);
            // Lanes without a contact get a harmless unit distance and zero overlap.
            const Real inverse_distance = inverse_sqrt(select(touching, distance_squared, one));
            const Real distance = select(touching, distance_squared, one) * inverse_distance;
            const V normal = inverse_distance * separation;
            const Real overlap = select(touching, radius_i + radius_j - distance, zero);
            V contact_velocity{zero, zero, zero};
            if constexpr (NormalDamping || Tangential)
              contact_velocity = vi - V{Real::gather(a.vx, index), Real::gather(a.vy, index), Real::gather(a.vz, index)};
            Real arm_i = radius_i;
            if constexpr (Tangential) {
              // The spin term is normal to n: it matters only to the tangential force.
              arm_i = radius_i - arm_fraction * overlap;
              const Real arm_j = radius_j - arm_fraction * overlap;
              const V wj{Real::gather(a.wx, index), Real::gather(a.wy, index), Real::gather(a.wz, index)};
              contact_velocity = contact_velocity - cross(arm_i * wi + arm_j * wj, normal);
            }
            const auto c = contact_response<Real, NormalDamping, Tangential>(law, overlap, normal, contact_velocity);
            const Real normal_force = select(touching, c.normal_force, zero);
            force = force + normal_force * normal;
            if constexpr (Tangential) {
              const V tangential{select(touching, c.tangential_force.x, zero),
                                 select(touching, c.tangential_force.y, zero),
                                 select(touching, c.tangential_force.z, zero)};
              force = force + tangential;
              grain_torque = grain_torque - arm_i * cross(normal, tangential);
              friction = friction + tangential;
            }
            if constexpr (NormalDamping && Ledger)
              collision = collision + (normal_force - select(touching, c.elastic_force, zero)) * normal;
            if (onset) {
              const auto young = young_contacts(touching, c, overlap, onset_dt);
              if (any(young)) [[unlikely]]
                onset_sums.template add_pairs<Tangential, Ledger>(law, young, c, overlap, onset_dt, normal, arm_i);
            }
            // Each pair is visited from both sides: each visit books half its energy.
            energy = energy + Real(0.5) * select(touching, c.elastic_energy, zero);
            excess = fmax(excess, select(touching, overlap - overlap_limit * fmin(radius_i, radius_j), zero));
          }
        };
        if (periods.any)
          contact_rows(std::true_type{});
        else
          contact_rows(std::false_type{});

        V torque = grain_torque, wall_collision{zero, zero, zero}, wall_contact_friction{zero, zero, zero};
        // A wall's distance: one multiply-add for a normal +-e_axis (walls_now.hpp).
        auto wall_distance = [&](const WallNow& wall) __attribute__((always_inline)) {
          const int axis = wall.axis;
          if (axis >= 0)
            return Real(wall.normal[axis]) * (axis == 0 ? ri.x : axis == 1 ? ri.y : ri.z) - Real(wall.offset);
          return Real(wall.normal[0]) * ri.x + Real(wall.normal[1]) * ri.y + Real(wall.normal[2]) * ri.z -
                 Real(wall.offset);
        };
        // The nearest wall: per axis, the innermost walls normal to it (one
        // subtraction each, as a box's six cost before walls were planes),
        // then any other.
        Real nearest = fmin(fmin(fmin(ri.x - axis_low[0], axis_high[0] - ri.x),
                                 fmin(ri.y - axis_low[1], axis_high[1] - ri.y)),
                            fmin(ri.z - axis_low[2], axis_high[2] - ri.z));
        for (int k = 0; k < oblique_count; ++k) nearest = fmin(nearest, wall_distance(walls[oblique[k]]));
        if (check_outside) {
          // After the drift: behind a wall, or not finite, which a NaN or an
          // infinity in the coordinates' sum shows (ordered comparisons: NaN
          // fails). A sum of finite coordinates beyond 1e308 m counts too;
          // first_outside then finds no grain, and nothing is reported.
          const auto inside = (fabs(ri.x + ri.y + ri.z) <= largest_coordinate) & (nearest >= zero);
          outside += count(and_not(valid, inside));
        }
        // Most grains touch no wall: one test rules out all of them for the vector.
        const bool near_wall = any(valid & (nearest < radius_i));
        for (int w = 0; near_wall && w < wall_count; ++w) {
          const V n{Real(walls[w].normal[0]), Real(walls[w].normal[1]), Real(walls[w].normal[2])};
          const Real overlap_raw = radius_i - wall_distance(walls[w]);
          const auto touching = valid & (overlap_raw > zero);
          if (none(touching)) continue;
          in_contact = true;
          ++law_evaluations, law_contacts += count(touching);
          const Real overlap = select(touching, overlap_raw, zero);
          const Real arm = radius_i - wall_arm_fraction * overlap;
          const V wall_velocity{Real(walls[w].velocity[0]), Real(walls[w].velocity[1]), Real(walls[w].velocity[2])};
          const V contact_velocity = (vi - wall_velocity) - arm * cross(wi, n);
          const auto c = contact_response<Real, NormalDamping, Tangential>(law, overlap, n, contact_velocity);
          const Real normal_force = select(touching, c.normal_force, zero);
          const V tangential{select(touching, c.tangential_force.x, zero),
                             select(touching, c.tangential_force.y, zero),
                             select(touching, c.tangential_force.z, zero)};
          const V on_grain = normal_force * n + tangential;
          force = force + on_grain;
          if constexpr (Tangential) torque = torque - arm * cross(n, tangential);
          if constexpr (Ledger) {
            const Real collision_normal = normal_force - select(touching, c.elastic_force, zero);
            wall_collision = wall_collision + collision_normal * n;
            wall_contact_friction = wall_contact_friction + tangential;
            wall_collision_normal[w] = wall_collision_normal[w] + collision_normal;
            wall_friction[w][0] = wall_friction[w][0] + tangential.x;
            wall_friction[w][1] = wall_friction[w][1] + tangential.y;
            wall_friction[w][2] = wall_friction[w][2] + tangential.z;
          }
          wall_force[w][0] = wall_force[w][0] - on_grain.x;
          wall_force[w][1] = wall_force[w][1] - on_grain.y;
          wall_force[w][2] = wall_force[w][2] - on_grain.z;
          if (onset) {
            const auto young = young_contacts(touching, c, overlap, onset_dt);
            if (any(young)) [[unlikely]]
              onset_sums.template add_wall<Tangential, Ledger>(law, young, c, overlap, onset_dt, n, arm, tangential,
                                                               wall_onset_impulse[w], wall_onset_collision[w],
                                                               wall_onset_friction[w]);
          }
          energy = energy + select(touching, c.elastic_energy, zero);
          excess = fmax(excess, select(touching, overlap - overlap_limit * radius_i, zero));
        }

        // The second half-kick: v(t+dt) = v_predicted + dt/2 (a(t+dt) - a(t)),
        // and the onset impulses.
        const Real inv_mass = Real::load(a.inv_mass + base);
        const V force_before{Real::load(a.fx + base), Real::load(a.fy + base), Real::load(a.fz + base)};
        V v = vi;
        if (kick) {
          v = vi + (half_dt * inv_mass) * (force - force_before);
          if (onset_sums.any()) v = v + inv_mass * onset_sums[Onset::total];
          v.x.store(a.vx_kicked + base), v.y.store(a.vy_kicked + base), v.z.store(a.vz_kicked + base);
        }
        force.x.store(a.fx + base), force.y.store(a.fy + base), force.z.store(a.fz + base);
        V w = wi, torque_before{zero, zero, zero};
        Real inv_inertia = zero;
        if constexpr (Tangential) {
          inv_inertia = Real::load(a.inv_inertia + base);
          torque_before = V{Real::load(a.tx + base), Real::load(a.ty + base), Real::load(a.tz + base)};
          if (kick) {
            w = wi + (half_dt * inv_inertia) * (torque - torque_before);
            if (onset_sums.any()) w = w + inv_inertia * onset_sums[Onset::torque];
            w.x.store(a.wx_kicked + base), w.y.store(a.wy_kicked + base), w.z.store(a.wz_kicked + base);
          }
          torque.x.store(a.tx + base), torque.y.store(a.ty + base), torque.z.store(a.tz + base);
        }

        // Without a contact every channel's force is zero, and so are its sums.
        if (Ledger && in_contact) {
          const V g{zero, zero, gravity};
          const V acceleration = inv_mass * force - g;
          const V step_velocity = vi - half_dt * (inv_mass * force_before - g);  // dx/dt
          const V* along[3] = {&step_velocity, &v, &acceleration};
          for (int kind = 0; kind < 3; ++kind) {
            channel[kind][0] = channel[kind][0] + dot(collision, *along[kind]);
            channel[kind][1] = channel[kind][1] + dot(friction, *along[kind]);
            channel[kind][2] = channel[kind][2] + dot(wall_collision, *along[kind]);
            channel[kind][3] = channel[kind][3] + dot(wall_contact_friction, *along[kind]);
          }
          if (onset_sums.any()) {
            // An onset impulse J does the work J . dx over the step, booked in
            // `back` as the force 2 J / dt (System::book_transfers takes dt/2 of it).
            channel[0][0] = channel[0][0] + two_over_dt * dot(onset_sums[Onset::collision], step_velocity);
            channel[0][1] = channel[0][1] + two_over_dt * dot(onset_sums[Onset::friction], step_velocity);
            channel[0][2] = channel[0][2] + two_over_dt * dot(onset_sums[Onset::wall_collision], step_velocity);
            channel[0][3] = channel[0][3] + two_over_dt * dot(onset_sums[Onset::wall_friction], step_velocity);
          }
          if constexpr (Tangential) {
            // The spin part of the frictional work; the walls exert every torque the grains do not.
            const V wall_torque = torque - grain_torque;
            const V spin_acceleration = inv_inertia * torque;
            const V step_spin = wi - (half_dt * inv_inertia) * torque_before;
            const V* spin_along[3] = {&step_spin, &w, &spin_acceleration};
            for (int kind = 0; kind < 3; ++kind) {
              channel[kind][1] = channel[kind][1] + dot(grain_torque, *spin_along[kind]);
              channel[kind][3] = channel[kind][3] + dot(wall_torque, *spin_along[kind]);
            }
            if (onset_sums.any()) {
              const V grain_part = onset_sums[Onset::grain_torque];
              channel[0][1] = channel[0][1] + two_over_dt * dot(grain_part, step_spin);
              channel[0][3] = channel[0][3] + two_over_dt * dot(onset_sums[Onset::torque] - grain_part, step_spin);
            }
          }
        }
        // The list criterion after the next drift, by the same expressions as
        // Drift::group, from v(t + dt) and a(t + dt).
        {
          const Real ax = force.x * inv_mass, ay = force.y * inv_mass, az = force.z * inv_mass - gravity;
          const Real dx = ri.x + dt * (v.x + half_dt * ax) - Real::load(a.reference_x + base);
          const Real dy = ri.y + dt * (v.y + half_dt * ay) - Real::load(a.reference_y + base);
          const Real dz = ri.z + dt * (v.z + half_dt * az) - Real::load(a.reference_z + base);
          low_x = fmin(low_x, select(valid, dx, infinity)), high_x = fmax(high_x, select(valid, dx, -infinity));
          low_y = fmin(low_y, select(valid, dy, infinity)), high_y = fmax(high_y, select(valid, dy, -infinity));
          low_z = fmin(low_z, select(valid, dz, infinity)), high_z = fmax(high_z, select(valid, dz, -infinity));
          const Real ex = dx - shift_x, ey = dy - shift_y, ez = dz - shift_z;
          farthest = fmax(farthest, select(valid, ex * ex + ey * ey + ez * ez, zero));
        }
        // Per lane, the largest excess so far and its slot (the first on ties).
        if (in_contact) {
          const auto deeper = excess > worst;
          worst = select(deeper, excess, worst);
          worst_slot = select(deeper, Real::lane_index() + Real(static_cast<double>(base)), worst_slot);
        }
      }
    }

    VectorTotals totals{};
    totals.contact_energy = sum(energy);
    for (int w = 0; w < wall_count; ++w) {
      for (int k = 0; k < 3; ++k) totals.wall_force[w][k] = sum(wall_force[w][k]);
      for (int k = 0; k < 3; ++k) totals.wall_onset_impulse[w][k] = sum(wall_onset_impulse[w][k]);
      if constexpr (Ledger) {
        totals.wall_collision_normal[w] = sum(wall_collision_normal[w]);
        totals.wall_onset_collision[w] = sum(wall_onset_collision[w]);
        for (int k = 0; k < 3; ++k) totals.wall_onset_friction[w][k] = sum(wall_onset_friction[w][k]);
        for (int k = 0; k < 3; ++k) totals.wall_friction[w][k] = sum(wall_friction[w][k]);
      }
    }
    for (int kind = 0; kind < 3; ++kind)
      for (int c = 0; c < 4; ++c) totals.channel[kind][c] = sum(channel[kind][c]);
    double excesses[width], slots[width];
    worst.store(excesses), worst_slot.store(slots);
    totals.largest_excess = 0.0;
    totals.excess_slot = -1;
    for (int lane = 0; lane < width; ++lane) {
      const bool better = excesses[lane] > totals.largest_excess ||
                          (excesses[lane] == totals.largest_excess && excesses[lane] > 0.0 &&
                           static_cast<std::int64_t>(slots[lane]) < totals.excess_slot);
      if (better) totals.largest_excess = excesses[lane], totals.excess_slot = static_cast<std::int64_t>(slots[lane]);
    }
    totals.next_displacement_squared = largest(farthest);
    totals.next_displacement_low[0] = smallest(low_x), totals.next_displacement_high[0] = largest(high_x);
    totals.next_displacement_low[1] = smallest(low_y), totals.next_displacement_high[1] = largest(high_y);
    totals.next_displacement_low[2] = smallest(low_z), totals.next_displacement_high[2] = largest(high_z);
    totals.outside = outside;
    totals.law_evaluations = law_evaluations, totals.law_contacts = law_contacts;
    return totals;
  };
  VectorTotals result = over_group_ranges<VectorTotals>(arrays.groups, arrays.count, in.threads, range,
                                         [](VectorTotals total, const VectorTotals& part) {
                                           total.contact_energy += part.contact_energy;
                                           for (int w = 0; w < max_walls; ++w) {
                                             total.wall_collision_normal[w] += part.wall_collision_normal[w];
                                             total.wall_onset_collision[w] += part.wall_onset_collision[w];
                                             for (int k = 0; k < 3; ++k) {
                                               total.wall_force[w][k] += part.wall_force[w][k];
                                               total.wall_friction[w][k] += part.wall_friction[w][k];
                                               total.wall_onset_impulse[w][k] += part.wall_onset_impulse[w][k];
                                               total.wall_onset_friction[w][k] += part.wall_onset_friction[w][k];
                                             }
                                           }
                                           for (int kind = 0; kind < 3; ++kind)
                                             for (int c = 0; c < 4; ++c) total.channel[kind][c] += part.channel[kind][c];
                                           if (part.largest_excess > total.largest_excess)
                                             total.largest_excess = part.largest_excess,
                                             total.excess_slot = part.excess_slot;
                                           if (part.next_displacement_squared > total.next_displacement_squared)
                                             total.next_displacement_squared = part.next_displacement_squared;
                                           for (int k = 0; k < 3; ++k) {
                                             if (part.next_displacement_low[k] < total.next_displacement_low[k])
                                               total.next_displacement_low[k] = part.next_displacement_low[k];
                                             if (part.next_displacement_high[k] > total.next_displacement_high[k])
                                               total.next_displacement_high[k] = part.next_displacement_high[k];
                                           }
                                           total.outside += part.outside;
                                           total.law_evaluations += part.law_evaluations;
                                           total.law_contacts += part.law_contacts;
                                           return total;
                                         });
  return result;
}

using VectorKernel = VectorTotals (*)(const VectorInput&, const GroupArrays&);

// The instance for the features in use.
template <class Real>
VectorKernel select_vector_kernel(bool damping, bool tangential, bool ledger) {
  const VectorKernel table[2][2][2] = {
      {{step_pass_simd<Real, false, false, false>, step_pass_simd<Real, false, false, true>},
       {step_pass_simd<Real, false, true, false>, step_pass_simd<Real, false, true, true>}},
      {{step_pass_simd<Real, true, false, false>, step_pass_simd<Real, true, false, true>},
       {step_pass_simd<Real, true, true, false>, step_pass_simd<Real, true, true, true>}}};
  return table[damping][tangential][ledger];
}

}  // namespace pdem
