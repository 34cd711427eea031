#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Trajectories and state files as other programs read them, and a run that
goes on from a state: pdem run --dump and --write-state, pdem trace --dump,
read by ASE (positions inside the cell, velocities and masses as pdem has
them, one frame per --every steps); pdem run --state --continue starts where
the state was, with no settling, stationary within the first window, at the
z_amp of the run that wrote the state (within their standard errors).
Usage: check_trajectories.py PDEM SCENES_DIR"""
import json
import math
import subprocess
import sys
import tempfile

import numpy as np
from ase.io import read

pdem, scenes = sys.argv[1], sys.argv[2]
scene = [f"{scenes}/paper-optimum.toml", "--set", "grains.count=40", "--set", "run.max_cycles=60"]


def run(arguments):
    result = subprocess.run([pdem] + arguments, capture_output=True, text=True)
    assert result.returncode == 0, (arguments, result.stderr[-2000:])
    return result


with tempfile.TemporaryDirectory() as work:
    first = json.loads(run(["run"] + scene + ["--f", "15", "--write-state", f"{work}/state.xyz",
                                              "--dump", f"{work}/run.xyz", "--every", "5000", "--json"]).stdout)
    point = first["points"][0]
    state = read(f"{work}/state.xyz")
    cell = state.cell.lengths()
    positions = state.get_positions()
    assert len(state) == 40
    assert (positions >= 0).all() and (positions <= cell).all(), "positions lie inside the cell ASE reads"
    assert np.allclose(state.get_masses(), first["meta"]["grain_mass"], rtol=1e-15), state.get_masses()[:3]
    assert np.allclose(state.get_velocities(), state.arrays["velo"], rtol=1e-12, atol=0), "ASE's velocities are pdem's"
    assert abs(state.info["Time"] - point["cycles"] / 15.0) < 1e-9, state.info["Time"]
    assert state.info["pdem_frequency"] == 15
    frames = read(f"{work}/run.xyz", index=":")
    steps = point["steps"]
    assert len(frames) == steps // 5000, (len(frames), steps)
    floors = [frame.info["pdem_floor"] for frame in frames]
    assert max(floors) - min(floors) > point["z_amp"], "each frame records where the enclosure was"
    for frame in frames[::50]:
        p = frame.get_positions()
        assert (p >= 0).all() and (p <= frame.cell.lengths()).all()

    # The trace's frames: the recording's start and every 20th of a cycle of its 2 cycles.
    run(["trace"] + scene + ["--f", "15", "--cycles", "2", "--dump", f"{work}/trace.xyz"])
    assert len(read(f"{work}/trace.xyz", index=":")) == 2 * 20 + 1

    # Going on from the state: no settling, stationary at once, the same z_amp.
    going_on = json.loads(run(["run"] + scene + ["--f", "15", "--state", f"{work}/state.xyz", "--continue",
                                                 "--json"]).stdout)["points"][0]
    assert going_on["start"] == "continued" and going_on["settled"] is False and going_on["bed_height"] is None
    assert going_on["stationarity"] == "stationary", going_on["stationarity_reason"]
    bound = 3 * math.hypot(point["z_amp_sem"], going_on["z_amp_sem"]) + 0.5 * 0.01 * point["z_amp"]
    assert abs(going_on["z_amp"] - point["z_amp"]) < bound, (going_on["z_amp"], point["z_amp"], bound)
    refused = subprocess.run([pdem, "run"] + scene + ["--continue"], capture_output=True, text=True)
    assert refused.returncode == 2 and "--continue needs --state" in refused.stderr, refused.stderr
print("trajectories: ASE reads the state and both dumps; --continue goes on at the same z_amp")
