#!/usr/bin/env bash
# Installs pdem from the build tree into a temporary prefix, then configures,
# builds and runs the consumer project against it with the same compiler
# (OpenMP runtimes differ between compilers).
#   run.sh BUILD_DIR CXX_COMPILER
set -euo pipefail
build=$1
compiler=$2
source_dir=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
echo "1 passed, 0 failed"
