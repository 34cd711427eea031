// SPDX-License-Identifier: MIT
// Run-time choice of the step kernels: instruction set (cpuid) and the
// compile-time instance for the features the scene uses; and the adapters
// between the System's types and the vector code's plain ones.
#include <string>
#include <unistd.h>

#include "pdem/error.hpp"
#include "pdem/instruction_set.hpp"
#include "simd_kernels.hpp"
#include "step_kernels.hpp"

namespace pdem {

VectorKernel select_avx512_kernel(bool damping, bool tangential, bool ledger);
VectorKernel select_avx2_kernel(bool damping, bool tangential, bool ledger);

static_assert(group_width == NeighborList::group_width, "the vector pass's group width is the list's");

namespace {

// The vector pass drifts the grains just ahead of their forces while its
// lookahead's grains stay in the second-level cache (simd_kernels.hpp):
// the cache's size over 256 bytes a grain (their state, position records
// and list), the window measured best on a 2 MB cache; 8192 grains where
// the size is unknown.
std::int64_t drift_ahead_window_grains() {
  static const std::int64_t grains = [] {
    const long bytes = ::sysconf(_SC_LEVEL2_CACHE_SIZE);
    return bytes > 0 ? static_cast<std::int64_t>(bytes) / 256 : std::int64_t{8192};
  }();
  return grains;
}

GroupArrays group_arrays(const NeighborList& list, ParticleArrays& p) {
  return {static_cast<std::int64_t>(p.size()), static_cast<std::int64_t>(list.group_count()),
          NeighborList::group_width, list.counts(), list.group_offsets(), list.group_rows(), list.entries(),
          list.reference_x(), list.reference_y(), list.reference_z(),
          p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
          p.wx.data(), p.wy.data(), p.wz.data(), p.vx_kicked.data(), p.vy_kicked.data(), p.vz_kicked.data(),
          p.wx_kicked.data(), p.wy_kicked.data(), p.wz_kicked.data(),
          p.radius.data(), p.inv_mass.data(), p.inv_inertia.data(),
          p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(), p.tz.data(), p.position_records.data()};
}

template <InstructionSet Set, bool NormalDamping, bool Tangential, bool Ledger>
void pass_vector(const KernelInput& in, const NeighborList& list, ParticleArrays& p, ForceEvaluation& result,
                 PassReport& report) {
  static const VectorKernel kernel = Set == InstructionSet::avx512
                                         ? select_avx512_kernel(NormalDamping, Tangential, Ledger)
                                         : select_avx2_kernel(NormalDamping, Tangential, Ledger);
  const VectorInput input{in.law, in.law.arm_overlap_fraction(), in.overlap_limit, in.largest_radius, in.walls,
                          in.wall_count, in.periods, in.gravity, in.dt, in.shift.x, in.shift.y, in.shift.z,
                          list.lookahead_groups(), drift_ahead_window_grains(), in.drift, in.kick, in.threads};
  const VectorTotals t = kernel(input, group_arrays(list, p));
  result.reset(in.wall_count);
  result.contact_energy = t.contact_energy;
  for (int w = 0; w < in.wall_count; ++w) {
    WallLoad& load = result.wall_loads[w];
    load.force = {t.wall_force[w][0], t.wall_force[w][1], t.wall_force[w][2]};
    const double* velocity = in.walls[w].velocity;
    load.power = dot(load.force, Vec3<double>{velocity[0], velocity[1], velocity[2]});
    result.wall_collision_normal[w] = t.wall_collision_normal[w];
    result.wall_friction[w] = {t.wall_friction[w][0], t.wall_friction[w][1], t.wall_friction[w][2]};
    load.onset_impulse = {t.wall_onset_impulse[w][0], t.wall_onset_impulse[w][1], t.wall_onset_impulse[w][2]};
    result.wall_onset_collision[w] = t.wall_onset_collision[w];
    result.wall_onset_friction[w] = {t.wall_onset_friction[w][0], t.wall_onset_friction[w][1], t.wall_onset_friction[w][2]};
  }
  result.overlap_limit_slot = static_cast<std::int32_t>(t.excess_slot);
  result.law = {t.law_evaluations, t.law_contacts};
  auto channels = [](const double (&c)[4]) { return ChannelWork{c[0], c[1], c[2], c[3]}; };
  report.sums = {channels(t.channel[0]), channels(t.channel[1]), channels(t.channel[2])};
  report.next_displacement_squared = t.next_displacement_squared;
  report.next_shift = midrange(t.next_displacement_low, t.next_displacement_high);
  report.first_outside = t.outside > 0 ? first_outside(in.walls, in.wall_count, p) : -1;
  if (in.kick) p.swap_in_kicked(Tangential);
}

template <InstructionSet Set>
StepPass select_vector_pass(bool damping, bool tangential, bool ledger) {
  const StepPass table[2][2][2] = {
      {{pass_vector<Set, false, false, false>, pass_vector<Set, false, false, true>},
       {pass_vector<Set, false, true, false>, pass_vector<Set, false, true, true>}},
      {{pass_vector<Set, true, false, false>, pass_vector<Set, true, false, true>},
       {pass_vector<Set, true, true, false>, pass_vector<Set, true, true, true>}}};
  return table[damping][tangential][ledger];
}

}  // namespace

bool instruction_set_supported(InstructionSet set) {
  switch (set) {
    case InstructionSet::automatic:
    case InstructionSet::scalar: return true;
    case InstructionSet::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case InstructionSet::avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }
  return false;
}

InstructionSet detect_instruction_set() {
  if (instruction_set_supported(InstructionSet::avx512)) return InstructionSet::avx512;
  if (instruction_set_supported(InstructionSet::avx2)) return InstructionSet::avx2;
  return InstructionSet::scalar;
}

const char* instruction_set_name(InstructionSet set) {
  switch (set) {
    case InstructionSet::automatic: return "automatic";
    case InstructionSet::scalar: return "scalar";
    case InstructionSet::avx2: return "avx2";
    case InstructionSet::avx512: return "avx512";
  }
  return "unknown";
}

int instruction_set_lanes(InstructionSet set) {
  switch (set == InstructionSet::automatic ? detect_instruction_set() : set) {
    case InstructionSet::avx512: return 8;
    case InstructionSet::avx2: return 4;
    default: return 1;
  }
}

StepPass select_step_pass(const ContactParameters& law, bool ledger, bool specialize, InstructionSet set) {
  if (!instruction_set_supported(set))
    throw Error(ErrorKind::invalid_argument, std::string("instruction set ") + instruction_set_name(set) +
                                                 " is not supported by this processor (it supports up to " +
                                                 instruction_set_name(detect_instruction_set()) + ")");
  const bool damping = !specialize || law.gamma_n > 0.0;
  const bool tangential = !specialize || law.has_tangential_force();
  switch (set == InstructionSet::automatic ? detect_instruction_set() : set) {
    case InstructionSet::avx512: return select_vector_pass<InstructionSet::avx512>(damping, tangential, ledger);
    case InstructionSet::avx2: return select_vector_pass<InstructionSet::avx2>(damping, tangential, ledger);
    default: return select_scalar_pass(damping, tangential, ledger);
  }
}

}  // namespace pdem
