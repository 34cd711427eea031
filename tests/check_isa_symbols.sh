#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Portability guard: the code compiled for AVX2 or AVX-512 must define no
# symbol another translation unit could share (an inline or template function
# whose copy the linker might pick for everyone, and which would then crash a
# processor without those instructions). Each such object may define only
# functions of its own vector type and its selector, and the compilers' own
# helpers, which hold no vector code: GCC's personality reference, and
# clang's __clang_call_terminate (two calls, for an exception leaving an
# OpenMP region).
#   check_isa_symbols.sh LIBPDEM_KERNEL.a
set -u
library=$1
failures=0
for isa in avx2 avx512; do
  symbols=$(nm -C --defined-only -A "$library" 2>/dev/null | grep "simd_kernels_$isa.cpp.o:" | grep -E ' [TWVu] ' |
    sed 's/^[^ ]* [0-9a-f]* [A-Za-z] //')
  if [ -z "$symbols" ]; then
    echo "FAIL: no symbols found for simd_kernels_$isa.cpp.o in $library"
    failures=$((failures + 1))
    continue
  fi
  foreign=$(grep -v -e "simd_$isa::" -e "select_${isa}_kernel(" -e "DW.ref.__gxx_personality_v0" \
    -e " __clang_call_terminate$" <<<"$symbols")
  if [ -n "$foreign" ]; then
    echo "FAIL: simd_kernels_$isa.cpp.o defines shared symbols:"
    echo "$foreign"
    failures=$((failures + 1))
  fi
done
echo "$((2 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
