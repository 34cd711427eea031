#!/usr/bin/env bash
# Installs pdem from the build tree into a temporary prefix, then builds and
# runs outside programs against it, as other simulators would:
#   - C++: the CMake project here (find_package(pdem), pdem::kernel, Eigen
#     maps of the whole-array state), with the same compiler (OpenMP
#     runtimes differ between compilers);
#   - C: tests/consumer/collision.c with the system's cc and pkg-config;
#   - Fortran: the installed module source and collision.f90 with gfortran;
# and checks that libpdem.so exports pdem.h's functions only.
#   run.sh BUILD_DIR CXX_COMPILER
set -euo pipefail
build=$1
compiler=$2
source_dir=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"

export PKG_CONFIG_PATH=$(find "$prefix" -name pdem.pc -printf '%h')
libdir=$(pkg-config --variable=libdir pdem)
cc -std=c99 -Wall -Wextra -pedantic -Werror "$source_dir/collision.c" $(pkg-config --cflags --libs pdem) -lm \
  -o "$work/c_collision"
LD_LIBRARY_PATH=$libdir "$work/c_collision"

(cd "$work" && gfortran -std=f2008 -Wall -Werror "$prefix/share/pdem/fortran/pdem.f90" "$source_dir/collision.f90" \
  $(pkg-config --libs pdem) -o "$work/fortran_collision")
LD_LIBRARY_PATH=$libdir "$work/fortran_collision"

# Exported: the pdem_* functions and the symbol version node, nothing else.
others=$(nm -D --defined-only "$libdir/libpdem.so" | awk '$3 !~ /^pdem_/ && $3 !~ /^PDEM_/')
if [ -n "$others" ]; then
  echo "libpdem.so exports symbols outside pdem.h:"
  echo "$others" | head
  exit 1
fi
soname=$(readelf -d "$libdir/libpdem.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
[ "$soname" = "libpdem.so.0.1" ] || { echo "unexpected SONAME '$soname'"; exit 1; }
echo "4 passed, 0 failed"
