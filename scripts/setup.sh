#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs pdem's build and run dependencies from Debian's packages.
# Idempotent: packages already present are skipped, and the package index is
# refreshed only when something has to be installed.
set -euo pipefail

packages=(
  cmake g++ make
  # pdem(1), generated from the --help texts at build
  help2man
  # the Fortran and pkg-config consumers of the C interface (examples/, tests/consumer)
  gfortran pkg-config
  libomp-dev
  libeigen3-dev
  libbenchmark-dev
  libgtest-dev
  libcli11-dev
  libtomlplusplus-dev
  nlohmann-json3-dev
  python3-matplotlib
  # the Python module (python)
  pybind11-dev python3-dev python3-numpy
  # `pip install .` into a virtual environment (pyproject.toml, setup.py; tests/check_pip_install.sh)
  python3-venv python3-pip python3-setuptools python3-wheel
  python3-scipy
  # the trajectories' and state files' reader of tests/check_trajectories.py
  python3-ase
  # scripts/test's sanitizer and fuzz stages: clang++, its sanitizer and
  # libFuzzer runtimes, and llvm-symbolizer for the reports' stacks.
  clang libclang-rt-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all dependencies present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
