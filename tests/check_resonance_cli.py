# SPDX-License-Identifier: MIT
"""pdem resonance and pdem sweep --resonance on the empty enclosure, whose
response is the analytic base-excited oscillator: f_r within 1e-3 Hz of the
closed-form peak, z_r within 1e-5 of the peak amplitude; the sweep's shards
merge to the whole resonance sweep (equal but for the points' wall_s); and
bad search settings are refused with exit 2.
Usage: check_resonance_cli.py PDEM SCENE (scenes/paper-empty.toml)"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

pdem, scene = sys.argv[1], sys.argv[2]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def peak(mass, spring, dashpot):
    """The transmissibility's maximum: (w / w_n)^2 = (sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2)."""
    zeta = dashpot / (2 * math.sqrt(spring * mass))
    ratio = math.sqrt((math.sqrt(1 + 8 * zeta**2) - 1) / (4 * zeta**2))
    f = ratio * math.sqrt(spring / mass) / (2 * math.pi)
    w = 2 * math.pi * f
    z = 0.0045 * math.sqrt((spring**2 + (dashpot * w) ** 2) / ((spring - mass * w * w) ** 2 + (dashpot * w) ** 2))
    return f, z


def without_wall_time(document):
    for case in document["cases"]:
        for point in case["points"]:
            del point["wall_s"]
        del case["wall_s"]
    return document


checked = 0
with tempfile.TemporaryDirectory() as work:
    single = subprocess.run([pdem, "resonance", scene, "--json"], check=True, capture_output=True, text=True)
    r = json.loads(single.stdout)
    f_exact, z_exact = peak(2.37, 21500.0, 7.6)
    check(abs(r["f_r"] - f_exact) < 1e-3, f"f_r {r['f_r']} against {f_exact}")
    check(abs(r["z_r"] / z_exact - 1) < 1e-5, f"z_r {r['z_r']} against {z_exact}")
    check(r["resolved"] and len(r["points"]) == r["evaluations"], "resolved, every point reported")
    checked += 3

    sweep = [pdem, "sweep", scene, "--resonance", "--grid", "enclosure.dashpot=5,7.6,20", "--f", "13:17"]
    subprocess.run(sweep + ["--out", f"{work}/whole"], check=True, capture_output=True)
    for k in (1, 2):
        subprocess.run(sweep + ["--shard", f"{k}/2", "--out", f"{work}/share{k}"], check=True, capture_output=True)
    subprocess.run([pdem, "merge", f"{work}/share1", f"{work}/share2", "--out", f"{work}/merged"], check=True,
                   capture_output=True)
    with open(f"{work}/whole/resonance.json") as handle:
        whole = json.load(handle)
    with open(f"{work}/merged/resonance.json") as handle:
        merged = json.load(handle)
    for case in whole["cases"]:
        f_exact, z_exact = peak(2.37, 21500.0, case["enclosure.dashpot"])
        check(abs(case["f_r"] - f_exact) < 1e-3, f"dashpot {case['enclosure.dashpot']}: f_r {case['f_r']}, {f_exact}")
        check(abs(case["z_r"] / z_exact - 1) < 1e-5, f"dashpot {case['enclosure.dashpot']}: z_r")
        checked += 2
    check(without_wall_time(whole) == without_wall_time(merged), "merged resonance.json equals the whole sweep's")
    with open(f"{work}/whole/resonance.csv") as handle:
        rows = list(csv.DictReader(handle))  # one header line: the names
    units = whole["units"]
    check(units["f_r"] == "Hz" and units["z_r"] == "m" and units["enclosure.dashpot"] == "N s/m",
          "resonance.json's units give resonance.csv's columns' units")
    check(set(units) == set(rows[0]), "a unit for every column of resonance.csv")
    check([row["enclosure.dashpot"] for row in rows] == ["5", "7.6", "20"], "resonance.csv keeps the keys as written")
    check(all(abs(float(row["f_r"]) - c["f_r"]) <= 1e-12 * c["f_r"] for row, c in zip(rows, whole["cases"])),
          "resonance.csv and .json agree")
    checked += 3

    for arguments, words in [(["resonance", scene, "--df", "0"], "--df must be in (0, 100]"),
                             (["resonance", scene, "--f", "17:13"], "--f must be a range a:b"),
                             (["resonance", scene, "--model", "lumped"], "--model must be"),
                             (["resonance", scene, "--grid-points", "2"], "--grid-points must be in [3, 1000]"),
                             (["sweep", scene, "--f", "10", "--model", "zero-restitution"], "add --resonance")]:
        out = f"{work}/refused"
        result = subprocess.run([pdem, *arguments, "--out", out], capture_output=True, text=True)
        check(result.returncode == 2 and words in result.stderr, f"{words}: exit {result.returncode}, {result.stderr}")
        check(not os.path.exists(out), f"{words}: output written despite the error")
        checked += 2

for failure in failures:
    print("FAIL", failure)
print(f"{checked - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
