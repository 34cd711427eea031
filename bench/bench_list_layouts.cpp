// SPDX-License-Identifier: MIT
// Which list layout for the contact forces (the speed issue's first item):
// the grain-grain forces and torques alone (the paper's law with every
// feature; no walls, ledger or integration), AVX-512 only (it skips itself
// elsewhere), on the dense bed of bench_bed.cpp at N = 1e4 and 1e5 and on a
// snapshot of the paper's damper (N = 250, spring mode, as bench_damper.cpp
// times it), with
//
//   full (half:0): the kernel's layout (neighbor_list.hpp) and loop: every
//         pair stored for both grains, one grain per lane, contact rows merged
//         as in simd_kernels.hpp; a grain's force is complete when its group
//         is done, and nothing is written to other grains;
//   half (half:1): each pair once, for its lower slot, in rows that never
//         name a partner twice (conflict-free), so the partners' forces and
//         torques are updated by gather, add and masked scatter: half the
//         law's evaluations and distance tests, and six gathers and six
//         scatters more per contact row.
//
// Both give the same forces (checked before timing). In the damper, where
// few listed pairs touch, the distance tests are most of the work. This is a
// study of the layout, not the kernel, whose step adds walls, kick, ledger
// and the list criterion in the same pass (which a half list would split in
// two).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "damper.hpp"
#include "list_layouts.hpp"
#include "pdem/instruction_set.hpp"
#include "pdem/neighbor_list.hpp"
#include "pdem/particles.hpp"

namespace {

namespace study = pdem::layout_study;
constexpr int width = pdem::NeighborList::group_width;
constexpr double diameter = 0.006, pitch = 0.999 * diameter;

struct Bed {
  pdem::ParticleArrays p;
  pdem::NeighborList full;
  std::vector<std::int32_t> half_offsets, half_rows, half_entries;
  std::vector<std::uint8_t> half_masks;
  std::int64_t groups = 0;
};

// The full list (the kernel's) for grains in a box over a floor at floor_z,
// and the half list from it: each pair for its lower slot, greedily into the
// first row where the lane is free and the partner not yet named; a lane
// without a pair holds its own slot, masked off.
void build_lists(Bed& bed, const pdem::Periodicity& periods, double skin) {
  const auto count = static_cast<std::int64_t>(bed.p.size());
  bed.full.build(bed.p, periods, skin);
  bed.groups = (count + width - 1) / width;
  for (std::int64_t g = 0; g < bed.groups; ++g) {
    std::vector<std::array<std::int32_t, width>> rows;
    std::vector<std::uint8_t> masks;
    for (int lane = 0; lane < width && g * width + lane < count; ++lane) {
      const auto i = static_cast<std::size_t>(g * width + lane);
      for (std::int32_t s = 0; s < bed.full.neighbor_count(i); ++s) {
        const std::int32_t j = bed.full.neighbor(i, s);
        if (static_cast<std::size_t>(j) < i) continue;
        auto names = [&](std::size_t r) {  // does a listed lane of row r name j?
          for (int l = 0; l < width; ++l)
            if ((masks[r] >> l & 1u) && rows[r][l] == j) return true;
          return false;
        };
        std::size_t r = 0;
        while (r < rows.size() && ((masks[r] >> lane & 1u) || names(r))) ++r;
        if (r == rows.size()) {
          std::array<std::int32_t, width> own{};
          for (int l = 0; l < width; ++l) own[l] = static_cast<std::int32_t>(std::min(g * width + l, count - 1));
          rows.push_back(own), masks.push_back(0);
        }
        rows[r][lane] = j, masks[r] = static_cast<std::uint8_t>(masks[r] | 1u << lane);
      }
    }
    bed.half_offsets.push_back(static_cast<std::int32_t>(bed.half_entries.size()));
    bed.half_rows.push_back(static_cast<std::int32_t>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      bed.half_entries.insert(bed.half_entries.end(), rows[r].begin(), rows[r].end());
      bed.half_masks.push_back(masks[r]);
    }
  }
}

// The lattice of bench_bed.cpp (each grain touching its six lattice
// neighbours), with small random displacements, velocities and spins, and its
// lists.
void make_bed(std::int64_t count, Bed& bed) {
  const auto side = static_cast<std::int64_t>(std::ceil(std::cbrt(static_cast<double>(count))));
  bed.p.resize(static_cast<std::size_t>(count));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-1e-6, 1e-6), speed(-1e-3, 1e-3), spin(-1.0, 1.0);
  const double radius = 0.5 * diameter, mass = 7800.0 * 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
  for (std::int64_t k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    bed.p.x[i] = (static_cast<double>(k % side) + 0.5) * pitch + jitter(rng);
    bed.p.y[i] = (static_cast<double>((k / side) % side) + 0.5) * pitch + jitter(rng);
    bed.p.z[i] = (static_cast<double>(k / (side * side)) + 0.5) * pitch + jitter(rng);
    bed.p.vx[i] = speed(rng), bed.p.vy[i] = speed(rng), bed.p.vz[i] = speed(rng);
    bed.p.wx[i] = spin(rng), bed.p.wy[i] = spin(rng), bed.p.wz[i] = spin(rng);
    bed.p.radius[i] = radius, bed.p.mass[i] = mass, bed.p.inv_mass[i] = 1.0 / mass;
    bed.p.inv_inertia[i] = 1.0 / (0.4 * mass * radius * radius);
    bed.p.id[i] = static_cast<std::int32_t>(k);
  }
  build_lists(bed, pdem::Periodicity{}, 0.1 * diameter);
}

// The paper's damper as bench_damper.cpp times it (spring mode, 15 Hz, three
// drive cycles past the start), then stepped on to the first step with at
// least ten grain-grain contacts, so that the forces have something to
// compare; its grains and their lists, with the System's skin. Returns
// whether it found those contacts within a drive cycle.
bool make_damper(Bed& bed) {
  pdem::damper::Scene scene;
  pdem::damper::Damper damper(scene);
  damper.settle();
  damper.start_drive(15.0);
  for (std::int64_t k = 0; k < 3 * damper.steps_per_cycle(); ++k) damper.step();
  auto grain_contacts = [&] {
    std::int64_t found = 0;
    for (const pdem::Contact& c : damper.grains().contacts()) found += c.other >= 0 ? 1 : 0;
    return found;
  };
  for (std::int64_t k = 0; k < damper.steps_per_cycle() && grain_contacts() < 10; ++k) damper.step();
  const bool found = grain_contacts() >= 10;
  pdem::System& grains = damper.grains();
  bed.p.resize(grains.size());
  double largest_radius = 0.0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const pdem::ParticleState g = grains.particle(static_cast<std::int32_t>(i));
    bed.p.x[i] = g.position.x, bed.p.y[i] = g.position.y, bed.p.z[i] = g.position.z;
    bed.p.vx[i] = g.velocity.x, bed.p.vy[i] = g.velocity.y, bed.p.vz[i] = g.velocity.z;
    bed.p.wx[i] = g.angular_velocity.x, bed.p.wy[i] = g.angular_velocity.y, bed.p.wz[i] = g.angular_velocity.z;
    bed.p.radius[i] = g.radius, bed.p.mass[i] = g.mass, bed.p.inv_mass[i] = 1.0 / g.mass;
    bed.p.inv_inertia[i] = 1.0 / g.inertia;
    bed.p.id[i] = static_cast<std::int32_t>(i);
    largest_radius = std::max(largest_radius, g.radius);
  }
  const pdem::SystemConfig& config = grains.config();
  build_lists(bed, config.periodic, config.skin_fraction * 2.0 * largest_radius);
  return found;
}

// The damper's snapshot, made once per run (its making runs the damper for
// three drive cycles); null if it found no step with ten grain-grain contacts.
const Bed* damper_snapshot() {
  static const Bed bed = [] {
    Bed made;
    if (!make_damper(made)) made.p.resize(0);
    return made;
  }();
  return bed.p.size() > 0 ? &bed : nullptr;
}

bool damper_snapshot_available(benchmark::State& state) {
  if (damper_snapshot() != nullptr) return true;
  state.SkipWithError("the damper made no step with ten grain-grain contacts within a drive cycle");
  return false;
}

study::GrainArrays grain_arrays(const Bed& bed) {
  const pdem::ParticleArrays& p = bed.p;
  double largest_radius = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) largest_radius = std::max(largest_radius, p.radius[i]);
  return {p.x.data(),  p.y.data(),  p.z.data(),  p.vx.data(), p.vy.data(), p.vz.data(),
          p.wx.data(), p.wy.data(), p.wz.data(), p.radius.data(), largest_radius, bed.groups};
}

study::FullList full_list(const Bed& bed) {
  return {bed.full.counts(), bed.full.group_offsets(), bed.full.group_rows(), bed.full.entries()};
}

// Skips the benchmark where the study's AVX-512 loops cannot run.
bool avx512_available(benchmark::State& state) {
  if (pdem::instruction_set_supported(pdem::InstructionSet::avx512)) return true;
  state.SkipWithError("needs AVX-512");
  return false;
}

// Times one layout's forces on a snapshot, after checking that both layouts agree.
void time_layout(benchmark::State& state, const Bed& bed, bool half) {
  const pdem::ParticleArrays& p = bed.p;
  const study::GrainArrays grains = grain_arrays(bed);
  const study::FullList full = full_list(bed);
  const study::HalfList half_list{bed.half_offsets.data(), bed.half_rows.data(), bed.half_entries.data(),
                                  bed.half_masks.data()};
  const std::int64_t padded = bed.groups * width;
  const pdem::ContactParameters law;
  std::vector<double> storage[2][6];
  study::Forces forces[2];
  for (int k = 0; k < 2; ++k) {
    for (auto& a : storage[k]) a.assign(static_cast<std::size_t>(padded), 0.0);
    forces[k] = {storage[k][0].data(), storage[k][1].data(), storage[k][2].data(),
                 storage[k][3].data(), storage[k][4].data(), storage[k][5].data()};
  }
  // The half list adds to its outputs: zeroed here, and within the timing.
  auto half_pass = [&] {
    for (auto& a : storage[1]) std::fill(a.begin(), a.end(), 0.0);
    study::forces_half_list(grains, half_list, law, forces[1]);
  };
  // Both layouts give the same forces, to round-off (their sums run in another order).
  study::forces_full_list(grains, full, law, forces[0]);
  half_pass();
  double largest[2] = {0.0, 0.0}, difference[2] = {0.0, 0.0};  // forces, torques
  for (int c = 0; c < 6; ++c)
    for (std::size_t i = 0; i < p.size(); ++i) {
      largest[c / 3] = std::max(largest[c / 3], std::fabs(storage[0][c][i]));
      difference[c / 3] = std::max(difference[c / 3], std::fabs(storage[0][c][i] - storage[1][c][i]));
    }
  if (!(largest[0] > 0.0 && largest[1] > 0.0)) {
    state.SkipWithError("the snapshot has no contacts: nothing to compare");
    return;
  }
  if (!(difference[0] <= 1e-10 * largest[0] && difference[1] <= 1e-10 * largest[1])) {
    state.SkipWithError("the half list's forces differ from the full list's");
    return;
  }
  for (auto _ : state) {
    if (half)
      half_pass();
    else
      study::forces_full_list(grains, full, law, forces[0]);
    benchmark::ClobberMemory();
  }
  std::int64_t touching_pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::int32_t s = 0; s < bed.full.neighbor_count(i); ++s) {
      const auto j = static_cast<std::size_t>(bed.full.neighbor(i, s));
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double reach = p.radius[i] + p.radius[j];
      if (j > i && dx * dx + dy * dy + dz * dz < reach * reach) ++touching_pairs;
    }
  state.counters["contacts_per_grain"] = 2.0 * static_cast<double>(touching_pairs) / static_cast<double>(p.size());
  std::int64_t rows = 0;
  for (std::int64_t g = 0; g < bed.groups; ++g)
    rows += half ? bed.half_rows[static_cast<std::size_t>(g)] : bed.full.group_rows()[g];
  state.counters["rows_per_group"] = static_cast<double>(rows) / static_cast<double>(bed.groups);
  state.counters["force_difference"] = difference[0] / largest[0];
  state.counters["torque_difference"] = difference[1] / largest[1];
  state.counters["time_per_particle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(p.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(half ? "half list" : "full list");
}

void list_layout_forces(benchmark::State& state) {
  if (!avx512_available(state)) return;
  Bed bed;
  make_bed(state.range(0), bed);
  time_layout(state, bed, state.range(1) == 1);
}
BENCHMARK(list_layout_forces)->ArgNames({"N", "half"})->ArgsProduct({{10000, 100000}, {0, 1}})->Unit(benchmark::kMillisecond);

void damper_list_layout_forces(benchmark::State& state) {
  if (!avx512_available(state) || !damper_snapshot_available(state)) return;
  time_layout(state, *damper_snapshot(), state.range(0) == 1);
}
BENCHMARK(damper_list_layout_forces)->ArgName("half")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// On the same snapshot, the full list's distance tests alone (no law): the
// part of the damper's forces that any full-list kernel pays for its rows.
void damper_distance_tests(benchmark::State& state) {
  if (!avx512_available(state) || !damper_snapshot_available(state)) return;
  const Bed& bed = *damper_snapshot();
  const study::GrainArrays grains = grain_arrays(bed);
  const study::FullList full = full_list(bed);
  std::int64_t touching = 0;
  for (auto _ : state) {
    touching = study::touching_lanes_full_list(grains, full);
    benchmark::DoNotOptimize(touching);
  }
  std::int64_t rows = 0;
  for (std::int64_t g = 0; g < bed.groups; ++g) rows += bed.full.group_rows()[g];
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["time_per_row"] = benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(rows),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // Both sides of each touching pair.
  state.counters["touching_lanes"] = static_cast<double>(touching);
  state.SetLabel("full list");
}
BENCHMARK(damper_distance_tests)->Unit(benchmark::kMicrosecond);

// The floor under every layout above: the dense bed's touching pairs, each
// once, packed side by side in full lanes (padded with copies of the last),
// through the same law's forces and torques (row_contact) and nothing else:
// not the energy, the overlap guard, the young-contact test or the ledger's
// sums that the kernel adds per contact. A step of the bed costs at least
// time_per_pair times half its contacts_per_grain per grain.
void law_floor(benchmark::State& state) {
  if (!avx512_available(state)) return;
  Bed bed;
  make_bed(state.range(0), bed);
  const pdem::ParticleArrays& p = bed.p;
  enum { sx, sy, sz, radius_i, radius_j, vix, viy, viz, vjx, vjy, vjz, wix, wiy, wiz, wjx, wjy, wjz, columns };
  std::array<std::vector<double>, columns> c;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::int32_t s = 0; s < bed.full.neighbor_count(i); ++s) {
      const auto j = static_cast<std::size_t>(bed.full.neighbor(i, s));
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double contact = p.radius[i] + p.radius[j];
      if (j < i || dx * dx + dy * dy + dz * dz >= contact * contact) continue;
      const double row[columns] = {dx,       dy,       dz,       p.radius[i], p.radius[j], p.vx[i],
                                   p.vy[i],  p.vz[i],  p.vx[j],  p.vy[j],     p.vz[j],     p.wx[i],
                                   p.wy[i],  p.wz[i],  p.wx[j],  p.wy[j],     p.wz[j]};
      for (int k = 0; k < columns; ++k) c[k].push_back(row[k]);
    }
  const std::size_t pairs = c[0].size();
  if (pairs == 0) {
    state.SkipWithError("the bed has no touching pairs");
    return;
  }
  while (c[0].size() % width != 0)
    for (auto& column : c) column.push_back(column.back());
  const study::PackedPairs packed{c[sx].data(),  c[sy].data(),  c[sz].data(),  c[radius_i].data(), c[radius_j].data(),
                                  c[vix].data(), c[viy].data(), c[viz].data(), c[vjx].data(),      c[vjy].data(),
                                  c[vjz].data(), c[wix].data(), c[wiy].data(), c[wiz].data(),      c[wjx].data(),
                                  c[wjy].data(), c[wjz].data(), static_cast<std::int64_t>(c[0].size())};
  const pdem::ContactParameters law;
  for (auto _ : state) benchmark::DoNotOptimize(study::law_on_packed_pairs(packed, law));
  state.counters["contacts_per_grain"] = 2.0 * static_cast<double>(pairs) / static_cast<double>(p.size());
  state.counters["time_per_pair"] = benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(pairs),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel("packed pairs");
}
BENCHMARK(law_floor)->ArgName("N")->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// A floor under a free-flight step (study::free_flight_floor): the kernel's
// drift and, without contacts, its pass's work for each vector, in two lean
// loops, on N grains at rest in the cache. bench_bed's free_flight_step
// times the kernel on 250 grains.
void free_flight_floor(benchmark::State& state) {
  if (!avx512_available(state)) return;
  const auto count = static_cast<std::size_t>(state.range(0));
  pdem::ParticleArrays p;
  p.resize(count);
  // Padded to whole vectors, as the kernel's arrays are: the loops read the last vector whole.
  const std::size_t padded = (count + width - 1) / width * width;
  std::vector<double> reference(3 * padded);
  std::vector<std::int32_t> counts(padded, 0);
  const double box = 1.0;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> where(0.1 * box, 0.9 * box);
  for (std::size_t i = 0; i < count; ++i) {
    p.x[i] = reference[i] = where(rng), p.y[i] = reference[padded + i] = where(rng);
    p.z[i] = reference[2 * padded + i] = where(rng);
    p.radius[i] = 0.5 * diameter, p.mass[i] = 1e-3, p.inv_mass[i] = 1e3, p.inv_inertia[i] = 1e8;
  }
  const study::FreeFlightState grains{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                                      p.wx.data(), p.wy.data(), p.wz.data(), p.fx.data(), p.fy.data(), p.fz.data(),
                                      p.tx.data(), p.ty.data(), p.tz.data(), p.vx_kicked.data(), p.vy_kicked.data(),
                                      p.vz_kicked.data(), p.wx_kicked.data(), p.wy_kicked.data(), p.wz_kicked.data(),
                                      p.position_records.data(), p.radius.data(), p.inv_mass.data(),
                                      p.inv_inertia.data(), reference.data(), reference.data() + padded,
                                      reference.data() + 2 * padded, counts.data(), static_cast<std::int64_t>(count),
                                      box, 0.5 * diameter, {0.0, 0.0, 0.0}};
  for (auto _ : state) benchmark::DoNotOptimize(study::free_flight_floor(grains, 1e-9));
  state.counters["time_per_particle_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(count),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel("two lean loops");
}
BENCHMARK(free_flight_floor)->ArgName("N")->Arg(250)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
