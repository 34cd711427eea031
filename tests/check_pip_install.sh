#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `pip install --no-build-isolation .` as docs/library.md gives it, offline,
# into a fresh virtual environment of Debian's Python: the package has its
# metadata, imports without PYTHONPATH from anywhere, finds the installed
# scenes by name (the README's example, run outside the source tree), and
# its extension exports only its init function.
#   check_pip_install.sh SOURCE_DIR BUILD_DIR
# BUILD_DIR's extension is taken (setup.py's PDEM_CMAKE_BUILD_DIR) rather
# than built a second time; a build from nothing runs the same setup.py.
set -euo pipefail
source_dir=$1
build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
PDEM_CMAKE_BUILD_DIR=$build_dir "$work/venv/bin/pip" install --no-build-isolation --no-index --quiet "$source_dir"
cd "$work"
"$work/venv/bin/python" - <<'PY'
import importlib.metadata as metadata
import subprocess

import numpy as np
import pdem

assert metadata.version("pdem") == pdem.__version__, (metadata.version("pdem"), pdem.__version__)
assert metadata.metadata("pdem")["License"] == "MIT"
assert "/venv/" in pdem.__file__, pdem.__file__
assert "paper-optimum" in pdem.scenes(), pdem.scenes()

# The README's example.
system = pdem.System(walls=pdem.box_walls(0.05, 0.05, 0.05), gravity=0.0)
system.add_particles(positions=np.array([[0.025, 0.025, 0.0281], [0.025, 0.025, 0.0219]]),
                     radii=np.full(2, 0.003), masses=np.full(2, 9.08e-4),
                     velocities=np.array([[0.0, 0.0, -0.5], [0.0, 0.0, 0.5]]))
system.run(1e-7, 10000)
v = system.velocities
assert 0.5 < v[0, 2] - v[1, 2] < 1.0, v
model = pdem.model("sdof", [10.0, 15.0, 20.0], scene="paper-empty")
assert "/venv/" in model["meta"]["scene"], model["meta"]["scene"]
assert model["columns"]["z_amp_empty"].shape == (3,)

extension = pdem._pdem.__file__
exported = subprocess.run(["nm", "-D", "--defined-only", extension], capture_output=True, text=True, check=True)
symbols = [line.split()[-1] for line in exported.stdout.splitlines() if line.strip()]
assert symbols == ["PyInit__pdem"], symbols
print(f"pip install: pdem {pdem.__version__} in {pdem.__file__}, {len(pdem.scenes())} scenes, exports {symbols}")
PY
