// Run-time choice of the force kernel: instruction set (cpuid) and the
// compile-time instance for the features the scene uses.
#include <cmath>
#include <string>

#include "pdem/error.hpp"
#include "pdem/instruction_set.hpp"
#include "scalar_forces.hpp"
#include "simd_forces.hpp"
#include "wall_contacts.hpp"

namespace pdem {

GrainKernel select_avx512_grain_kernel(bool damping, bool tangential, bool ledger);
GrainKernel select_avx2_grain_kernel(bool damping, bool tangential, bool ledger);

namespace {

// The vector grain-grain loop of one instruction set, then the walls (scalar:
// few grains touch them) and the ledger's wall channels.
template <InstructionSet Set, bool NormalDamping, bool Tangential, bool Ledger>
void evaluate_forces_vector(const ContactParameters& law, const BoxGeometry& box, double floor_z, double floor_vz,
                            const NeighborList& neighbors, ParticleArrays& p, ForceEvaluation& result, int threads) {
  static const GrainKernel grains = Set == InstructionSet::avx512
                                        ? select_avx512_grain_kernel(NormalDamping, Tangential, Ledger)
                                        : select_avx2_grain_kernel(NormalDamping, Tangential, Ledger);
  LedgerChannels& ch = p.channels;
  const GrainArrays arrays{static_cast<std::int64_t>(p.size()), neighbors.offsets(), neighbors.neighbors(),
                           p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                           p.wx.data(), p.wy.data(), p.wz.data(), p.radius.data(),
                           p.fx.data(), p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(), p.tz.data(),
                           ch.collision_grain_x.data(), ch.collision_grain_y.data(), ch.collision_grain_z.data(),
                           ch.friction_grain_x.data(), ch.friction_grain_y.data(), ch.friction_grain_z.data(),
                           ch.friction_torque_grain_x.data(), ch.friction_torque_grain_y.data(),
                           ch.friction_torque_grain_z.data(), ch.collision_wall_x.data(), ch.collision_wall_y.data(),
                           ch.collision_wall_z.data(), ch.friction_wall_x.data(), ch.friction_wall_y.data(),
                           ch.friction_wall_z.data(), law.arm_overlap_fraction(), threads};
  result = ForceEvaluation{};
  const GrainTotals totals = grains(law, arrays);
  result.contact_energy = totals.contact_energy;
  if (totals.deepest_slot >= 0) {
    // Which neighbour: looked up once, for the stability guard's message.
    const std::int32_t i = static_cast<std::int32_t>(totals.deepest_slot);
    result.deepest_overlap_fraction = totals.deepest_overlap_fraction;
    result.deepest_slot = i;
    double best = -1.0;
    for (std::int32_t k = neighbors.offsets()[i]; k < neighbors.offsets()[i + 1]; ++k) {
      const std::int32_t j = neighbors.neighbors()[k];
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (overlap > best) best = overlap, result.deepest_other = j;
    }
  }
  add_wall_contacts<NormalDamping, Tangential, Ledger>(law, box, floor_z, floor_vz, neighbors, p, result);
}

template <InstructionSet Set>
ForceKernel select_vector_kernel(bool damping, bool tangential, bool ledger) {
  const ForceKernel table[2][2][2] = {
      {{evaluate_forces_vector<Set, false, false, false>, evaluate_forces_vector<Set, false, false, true>},
       {evaluate_forces_vector<Set, false, true, false>, evaluate_forces_vector<Set, false, true, true>}},
      {{evaluate_forces_vector<Set, true, false, false>, evaluate_forces_vector<Set, true, false, true>},
       {evaluate_forces_vector<Set, true, true, false>, evaluate_forces_vector<Set, true, true, true>}}};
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

ForceKernel select_force_kernel(const ContactParameters& law, bool ledger, bool specialize, InstructionSet set) {
  if (!instruction_set_supported(set))
    throw Error(ErrorKind::invalid_argument, std::string("instruction set ") + instruction_set_name(set) +
                                                 " is not supported by this processor (it supports up to " +
                                                 instruction_set_name(detect_instruction_set()) + ")");
  const bool damping = !specialize || law.gamma_n > 0.0;
  const bool tangential = !specialize || law.has_tangential_force();
  switch (set == InstructionSet::automatic ? detect_instruction_set() : set) {
    case InstructionSet::avx512: return select_vector_kernel<InstructionSet::avx512>(damping, tangential, ledger);
    case InstructionSet::avx2: return select_vector_kernel<InstructionSet::avx2>(damping, tangential, ledger);
    default: return select_scalar_kernel(damping, tangential, ledger);
  }
}

}  // namespace pdem
