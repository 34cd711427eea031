// SPDX-License-Identifier: MIT
#pragma once
// Which vector instructions the force kernel uses. The default build runs on
// any x86-64 and picks the widest set the processor has at run time.

namespace pdem {

enum class InstructionSet {
  automatic,  // the widest the processor supports
  scalar,     // the scalar kernel (no gathers; any x86-64)
  avx2,       // 4 doubles per register (AVX2 and FMA)
  avx512,     // 8 doubles per register (AVX-512 F and DQ)
};

// The widest instruction set this processor supports (never automatic).
InstructionSet detect_instruction_set();
bool instruction_set_supported(InstructionSet set);
const char* instruction_set_name(InstructionSet set);
// Doubles per register: 8, 4, or 1 for the scalar kernel (automatic: the widest available's).
int instruction_set_lanes(InstructionSet set);

}  // namespace pdem
