#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs pdem from the build tree into a temporary prefix, then builds and
# runs outside programs against it, as other simulators would:
#   - C++: examples/cpp, a CMake project (find_package(pdem), pdem::kernel with
#     Eigen maps of the whole-array state, pdem::damper on an installed
#     scene), with the same compiler (OpenMP runtimes differ between compilers);
#   - the installed pdem, plotting a short run with its installed scripts;
#   - the C example of docs/library.md, the README's Python example and
#     examples/python/collision.py (the same), run outside the source tree;
#   - C: examples/c/collision.c with the system's cc and pkg-config;
#   - Fortran: the installed module source and examples/fortran/collision.f90 with gfortran;
# and checks that libpdem.so exports pdem.h's functions only.
#   run.sh BUILD_DIR CXX_COMPILER
set -euo pipefail
build=$1
compiler=$2
source_dir=$(cd "$(dirname "$0")" && pwd)
examples=$(cd "$source_dir/../../examples" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake -S "$examples/cpp" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
"$work/build/damper_consumer" "$prefix/share/pdem/scenes/paper-optimum.toml"

# The installed pdem plots with its installed scripts (not the source
# tree's, which this machine also has): a short trace, through a stand-in for
# the installed plot_trace.py that notes its use and runs the real one.
plot_dir=$prefix/share/pdem/plot
mv "$plot_dir/plot_trace.py" "$plot_dir/real_plot_trace.py"
printf '%s\n' 'import pathlib, runpy, sys' \
  "pathlib.Path('$work/installed-script-ran').touch()" \
  "sys.argv[0] = '$plot_dir/real_plot_trace.py'" \
  "runpy.run_path(sys.argv[0], run_name='__main__')" >"$plot_dir/plot_trace.py"
(cd "$work" && "$prefix/bin/pdem" trace "$prefix/share/pdem/scenes/paper-optimum.toml" --f 15 --cycles 1 \
  --set grains.count=30 --set run.max_cycles=3 --out "$work/trace" --plot >/dev/null)
[ -f "$work/installed-script-ran" ] && [ -s "$work/trace/trace.png" ] ||
  { echo "pdem trace --plot from the installed prefix did not plot with the installed script"; exit 1; }

export PKG_CONFIG_PATH=$(find "$prefix" -name pdem.pc -printf '%h')
libdir=$(pkg-config --variable=libdir pdem)
cc -std=c99 -Wall -Wextra -pedantic -Werror "$examples/c/collision.c" $(pkg-config --cflags --libs pdem) -lm \
  -o "$work/c_collision"
LD_LIBRARY_PATH=$libdir "$work/c_collision"

# The C example of docs/library.md and the Python example of the README, as written there.
awk '/^```c$/{on=1; next} /^```$/{on=0} on' "$source_dir/../../docs/library.md" >"$work/guide.c"
cc -std=c99 -Wall -Werror "$work/guide.c" $(pkg-config --cflags --libs pdem) -o "$work/guide"
LD_LIBRARY_PATH=$libdir "$work/guide" | grep '^rebound 0\.85' >/dev/null || { echo "docs/library.md's C example failed"; exit 1; }
# Run outside the source tree: the example's scene, given by name, is the prefix's. The README's
# Python example is examples/python/collision.py, less the file's 3 header lines (compared, then run once).
python_dir=$(find "$prefix" -name '_pdem.cpython-*.so' -printf '%h' -quit)
if [ -n "$python_dir" ]; then
  awk '/^```python$/{on=1; next} /^```$/{on=0} on' "$source_dir/../../README.md" >"$work/example.py"
  tail -n +4 "$examples/python/collision.py" | cmp -s - "$work/example.py" ||
    { echo "the README's Python example and examples/python/collision.py (after its 3 header lines) differ"; exit 1; }
  (cd "$work" && PYTHONPATH=$(dirname "$python_dir") /usr/bin/python3 "$examples/python/collision.py") |
    grep '^restitution 0\.85' >/dev/null || { echo "examples/python/collision.py failed against the installed module"; exit 1; }
fi

(cd "$work" && gfortran -std=f2018 -Wall -Werror "$prefix/share/pdem/fortran/pdem.f90" "$examples/fortran/collision.f90" \
  $(pkg-config --libs pdem) -o "$work/fortran_collision")
LD_LIBRARY_PATH=$libdir "$work/fortran_collision"

# Every installed C++ header compiles alone under C++20; under C++17 the API says what it needs; the
# kernel's internal headers (the particle arrays, the neighbour list) are not installed.
for header in "$prefix"/include/pdem/*.hpp; do
  [ "$(basename "$header")" = eigen.hpp ] && continue  # needs Eigen's include path (examples/cpp/main.cpp uses it)
  echo "#include <pdem/$(basename "$header")>" | "$compiler" -std=c++20 -fsyntax-only -I"$prefix/include" -x c++ - ||
    { echo "installed header $(basename "$header") does not compile alone"; exit 1; }
done
for internal in neighbor_list.hpp particles.hpp aligned_array.hpp walls_now.hpp; do
  [ ! -e "$prefix/include/pdem/$internal" ] || { echo "internal header $internal is installed"; exit 1; }
done
cxx17=$(echo '#include <pdem/system.hpp>' | "$compiler" -std=c++17 -fsyntax-only -I"$prefix/include" -x c++ - 2>&1 || true)
grep -q "needs C++20" <<<"$cxx17" || { echo "the C++ API under C++17 does not say it needs C++20"; exit 1; }
grep -q '#define PDEM_VERSION_STRING "' "$prefix/include/pdem/version.hpp" || { echo "no pdem/version.hpp"; exit 1; }

# The man page, generated at build from the commands' --help texts (where help2man was found).
if [ -e "$build/driver/pdem.1" ]; then
  grep -q '^\.SH "COMMAND RUN"' "$prefix/share/man/man1/pdem.1" && grep -q -- '--write-state' "$prefix/share/man/man1/pdem.1" ||
    { echo "no installed pdem(1) with every command's options"; exit 1; }
fi

# Exported: the pdem_* functions and the symbol version node, nothing else.
others=$(nm -D --defined-only "$libdir/libpdem.so" | awk '$3 !~ /^pdem_/ && $3 !~ /^PDEM_/')
if [ -n "$others" ]; then
  echo "libpdem.so exports symbols outside pdem.h:"
  echo "$others" | head
  exit 1
fi
soname=$(readelf -d "$libdir/libpdem.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
[ "$soname" = "libpdem.so.0.1" ] || { echo "unexpected SONAME '$soname'"; exit 1; }
echo "consumer: every program built and ran against the installed package"
