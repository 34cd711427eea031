#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The stationarity test against long references (docs/stationarity.md).

For each case: a reference run of 300 cycles that never stops early
(run.block_cycles = run.max_cycles = 300: judged only at its end), whose cycles 101 to 300 give the reference means
(with their batch-means error, 10 batches), independent of the test; then
the case at pdem's default settings, compared with it. For two cases, 10
seeds of the grains' lattice at defaults: how often mean +- 2 sem covers the
reference. Writes a markdown report.

Usage: stationarity_study.py --pdem PATH --out DIR [--jobs N] [--report FILE]
Runs are kept under DIR and not rerun; the report is rewritten each time."""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import platform
import subprocess
from pathlib import Path

import check_full_run

ROOT = Path(__file__).resolve().parent.parent
OPTIMUM, TALL = str(ROOT / "scenes/paper-optimum.toml"), str(ROOT / "scenes/paper-tall.toml")
ELASTIC = ["--set", "contact.gamma_n=0", "--set", "contact.gamma_t=0"]
# name, scene, frequency, overrides; the optimum's peak is near 14.7 Hz and
# the tall box's near 15.1 Hz; 13 and 14 Hz lie on the optimum's irregular
# flank, 12 Hz below it.
CASES = [
    ("optimum", OPTIMUM, 12.0, []),
    ("optimum", OPTIMUM, 13.0, []),
    ("optimum", OPTIMUM, 14.0, []),
    ("optimum", OPTIMUM, 14.72, []),
    ("optimum", OPTIMUM, 15.0, []),
    ("optimum", OPTIMUM, 16.0, []),
    ("tall", TALL, 14.64, []),
    ("tall", TALL, 15.14, []),
]
SEEDED = [("optimum", OPTIMUM, 14.72), ("optimum", OPTIMUM, 14.0)]
SEEDS = range(1, 11)
REFERENCE_CYCLES, REFERENCE_FROM = 300, 100


def run(pdem, folder, arguments):
    if (folder / "run.json").exists():
        return
    folder.parent.mkdir(parents=True, exist_ok=True)
    result = subprocess.run([pdem, "run"] + arguments + ["--out", str(folder)], capture_output=True, text=True)
    if result.returncode != 0:
        (folder.parent / (folder.name + ".error")).write_text(result.stderr)


def point(folder):
    path = folder / "run.json"
    return json.load(open(path))["points"][0] if path.exists() else None


def reference(folder):
    """Means of cycles REFERENCE_FROM+1 .. end and their batch-means errors (10 batches)."""
    return check_full_run.reference(folder, REFERENCE_FROM)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdem", required=True)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--report", type=Path)
    a = parser.parse_args()
    jobs = []
    for name, scene, f, extra in CASES:
        tag = f"{name}-{f}"
        jobs.append((a.out / f"long-{tag}", [scene, "--f", str(f), "--set", f"run.block_cycles={REFERENCE_CYCLES}",
                                             "--set", f"run.max_cycles={REFERENCE_CYCLES}"] + extra))
        jobs.append((a.out / f"default-{tag}", [scene, "--f", str(f)] + extra))
    jobs.append((a.out / "default-elastic-14.35", [OPTIMUM, "--f", "14.35"] + ELASTIC))
    for name, scene, f in SEEDED:
        for seed in SEEDS:
            jobs.append((a.out / f"seed-{name}-{f}-{seed}", [scene, "--f", str(f), "--set", f"grains.seed={seed}"]))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        list(pool.map(lambda job: run(a.pdem, *job), jobs))

    lines = ["# The stationarity test against long references", "",
             f"`perf/stationarity_study.py --pdem PDEM --out DIR` on {platform.machine()}, one thread per point. "
             "Reference: a run of 300 cycles that never stops "
             "early, means of cycles 101 to 300 (+- two batch-means standard errors, 10 batches). Default: "
             "`pdem run SCENE --f F` at pdem's defaults. Deviations in % of the reference; `2 se` is the "
             "default point's reported two standard errors.", "",
             "| scene | f (Hz) | stationarity | cycles | z_amp (mm) | reference | deviation | 2 se | "
             "E_grains (J) | reference | deviation | 2 se | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, scene, f, extra in CASES:
        tag = f"{name}-{f}"
        p, long_folder = point(a.out / f"default-{tag}"), a.out / f"long-{tag}"
        if p is None or not (long_folder / "cycles.csv").exists():
            lines.append(f"| {name} | {f} | run failed | | | | | | | | | | |")
            continue
        (zr, zs), (er, es) = reference(long_folder)
        lines.append(
            f"| {name} | {f} | {p['stationarity']} | {p['cycles']} | {1e3 * p['z_amp']:.3f} | "
            f"{1e3 * zr:.3f} +- {2e3 * zs:.3f} | {100 * (p['z_amp'] / zr - 1):+.2f} | "
            f"{200 * p['z_amp_sem'] / zr:.2f} | {p['E_grains']:.4f} | {er:.4f} +- {2 * es:.4f} | "
            f"{100 * (p['E_grains'] / er - 1):+.2f} | {200 * p['E_grains_sem'] / er:.2f} | {p['wall_s']:.0f} |")
    p = point(a.out / "default-elastic-14.35")
    error = a.out / "default-elastic-14.35.error"
    lines += ["", "The elastic bed (optimum, gamma_n = gamma_t = 0, 14.35 Hz) at defaults: " +
              (f"`stationarity` {p['stationarity']}, `converged` {p['converged']}, {p['cycles']} cycles: "
               f"{p['stationarity_reason']}" if p else f"failed: {error.read_text().strip() if error.exists() else '?'}")]
    for name, scene, f in SEEDED:
        tag = f"{name}-{f}"
        (zr, zs), (er, es) = reference(a.out / f"long-{tag}")
        lines += ["", f"Ten seeds of the {name} at {f} Hz, defaults, against the seed-1 reference "
                  f"(z {1e3 * zr:.3f} mm, E {er:.4f} J): deviation over the point's own 2 se "
                  "(|ratio| <= 1: covered).", "",
                  "| seed | stationarity | cycles | z_amp (mm) | z dev / 2 se | E_grains (J) | E dev / 2 se |",
                  "|---|---|---|---|---|---|---|"]
        covered_z = covered_e = count = 0
        for seed in SEEDS:
            p = point(a.out / f"seed-{tag}-{seed}")
            if p is None:
                lines.append(f"| {seed} | run failed | | | | | |")
                continue
            # The reference's own error adds to the point's.
            rz = (p["z_amp"] - zr) / (2 * math.hypot(p["z_amp_sem"], zs))
            re = (p["E_grains"] - er) / (2 * math.hypot(p["E_grains_sem"], es))
            count += 1
            covered_z += abs(rz) <= 1
            covered_e += abs(re) <= 1
            lines.append(f"| {seed} | {p['stationarity']} | {p['cycles']} | {1e3 * p['z_amp']:.3f} | {rz:+.2f} | "
                         f"{p['E_grains']:.4f} | {re:+.2f} |")
        lines.append(f"\nCovered: z_amp {covered_z} of {count}, E_grains {covered_e} of {count}.")
    text = "\n".join(lines) + "\n"
    if a.report:
        a.report.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
