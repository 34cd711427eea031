#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""What a stationary point costs with each start (run.start): the cycles per
accepted point of a sweep of the paper's optimum (Fig. 3a's frequencies and
(gamma_n, gamma_t) sets), run at pdem's default settings once from the
zero-restitution model's stationary state and once from the linear steady
state of M + m_p, and how the two agree (difference over the combined two
standard errors). Writes a markdown report.

Usage: transient_cost.py --pdem PATH --out DIR [--sets N] [--threads N] [--report FILE]
--sets: how many of Fig. 3a's five (gamma_n, gamma_t) sets, in the order
below (default all). Sweeps are kept under DIR and not rerun."""
import argparse
import json
import math
import os
import statistics
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OPTIMUM = str(ROOT / "scenes/paper-optimum.toml")
FREQUENCIES = "5,7,9,10,11,12,12.5,13,13.5,13.75,14,14.25,14.5,14.75,15,15.25,15.5,15.75,16,16.5,17,18,20,22,25,28"
# Fig. 3a's sets: the reference, friction only, collisions only, both large, none.
SETS = [(3660, 10980), (0, 10980), (3660, 0), (10000, 10000), (0, 0)]
STARTS = ("zero-restitution", "linear")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdem", required=True)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--sets", type=int, default=len(SETS))
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--report", type=Path)
    a = parser.parse_args()
    sets = SETS[:a.sets]
    zip_n = ",".join(str(n) for n, _ in sets)
    zip_t = ",".join(str(t) for _, t in sets)
    points = {}
    for start in STARTS:
        folder = a.out / start
        if not (folder / "sweep.json").exists():
            subprocess.run([a.pdem, "sweep", OPTIMUM, "--f", FREQUENCIES, "--zip", f"contact.gamma_n={zip_n}", "--zip",
                            f"contact.gamma_t={zip_t}", "--set", f"run.start={start}", "--threads", str(a.threads),
                            "--out", str(folder)], check=True, capture_output=True)
        points[start] = json.load(open(folder / "sweep.json"))["points"]

    lines = ["# Cycles per stationary point, by start", "",
             f"`perf/transient_cost.py --pdem PDEM --out DIR --sets {a.sets}`: the optimum (N = 250, "
             f"L_z = 0.12255 m) at Fig. 3a's 26 frequencies, (gamma_n, gamma_t) in {sets}, pdem's default "
             "settings, `run.start` as named. Accepted: `converged` (stationary or imprecise).", "",
             "| start | points | accepted | stationary | imprecise | mean cycles per accepted point | "
             "median | wall s per accepted point |", "|---|---|---|---|---|---|---|---|"]
    for start in STARTS:
        p = points[start]
        accepted = [q for q in p if q["converged"]]
        cycles = [q["cycles"] for q in accepted]
        lines.append(f"| {start} | {len(p)} | {len(accepted)} | {sum(q['stationarity'] == 'stationary' for q in p)} | "
                     f"{sum(q['stationarity'] == 'imprecise' for q in p)} | {statistics.mean(cycles):.1f} | "
                     f"{statistics.median(cycles):.0f} | {statistics.mean(q['wall_s'] for q in accepted):.1f} |")
    lines += ["", "Agreement, points accepted with both starts: (z_amp difference) / (2 sqrt(sem_1^2 + sem_2^2)), "
              "and the same for E_grains.", "",
              "| gamma_n | gamma_t | f | cycles (zr / linear) | z_amp zr (mm) | z_amp linear (mm) | z ratio | "
              "E ratio |", "|---|---|---|---|---|---|---|---|"]
    beyond = 0
    compared = 0
    for q, r in zip(points[STARTS[0]], points[STARTS[1]]):
        keys = (q["contact.gamma_n"], q["contact.gamma_t"], q["f"])
        if not (q["converged"] and r["converged"]):
            lines.append(f"| {keys[0]} | {keys[1]} | {keys[2]} | {q['cycles']} / {r['cycles']} | "
                         f"{q['stationarity']} | {r['stationarity']} | | |")
            continue
        z = (q["z_amp"] - r["z_amp"]) / (2 * math.hypot(q["z_amp_sem"], r["z_amp_sem"]))
        e = (q["E_grains"] - r["E_grains"]) / (2 * math.hypot(q["E_grains_sem"], r["E_grains_sem"]) or 1.0)
        compared += 1
        beyond += abs(z) > 1 or abs(e) > 1
        lines.append(f"| {keys[0]} | {keys[1]} | {keys[2]} | {q['cycles']} / {r['cycles']} | "
                     f"{1e3 * q['z_amp']:.3f} | {1e3 * r['z_amp']:.3f} | {z:+.2f} | {e:+.2f} |")
    lines.append(f"\n{beyond} of {compared} points differ by more than two standard errors in z_amp or E_grains.")
    text = "\n".join(lines) + "\n"
    if a.report:
        a.report.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
