#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Points of a committed paper run against long references of their own.

An outside check of `paper/make_figures.py`'s output: it takes measured
points of the run's sweeps and resonance searches (OUT/runs/PANEL/HASH/
sweep.json or resonance.json), reruns each with its own scene, overrides,
case keys, frequency and start as a reference of --cycles cycles that never
stops early (run.block_cycles = run.max_cycles = --cycles: judged only at
its end), and compares the point's z_amp and grains' energy per cycle
(E_coll + E_fric) with the reference's means over the cycles after --from,
whose standard errors come from 10 batch means. A point whose test called
it `stationary` passes within 1 % in z_amp and 3 % in energy; any other
(`imprecise`, irregular) within two combined standard errors (its reported
one and the reference's). Writes a markdown report.

Usage: check_full_run.py --pdem PATH [--results paper/results] --out DIR
       [--panels fig5c-n,...] [--points N] [--seed S] [--cycles 600]
       [--from 200] [--jobs N] [--report FILE] [--no-run]
The references are kept under DIR and not rerun; they are run in the
points' order, so a check stopped early has checked a prefix of them
(--no-run reports it)."""
import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import platform
import random
import subprocess
from pathlib import Path

import pdem_csv

ROOT = Path(__file__).resolve().parent.parent
REGULAR_Z, REGULAR_E = 0.01, 0.03  # what a `stationary` default point must meet (issue 25's standard)


def measured_points(results, panels):
    """Every measured point of the run: (panel, run folder, point, scene, --set list)."""
    found = []
    # The shards' own outputs; a sweep's `merged` folder repeats their points.
    for output in sorted(results.glob("runs/*/*/*.json")):
        panel = output.relative_to(results / "runs").parts[0]
        if output.name not in ("sweep.json", "resonance.json") or (panels and panel not in panels):
            continue
        document = json.load(open(output))
        meta = document["meta"]
        cases = meta["sweep"]["cases"]
        base = [s for o in meta["overrides"] for s in ("--set", o)]
        if output.name == "sweep.json":
            count = len(meta["sweep"]["frequencies"])
            points = [(p, cases[p["index"] // count]) for p in document["points"]]
        else:
            points = [(p, cases[c["index"]]) for c in document["cases"] for p in c["points"]]
        for p, case in points:
            if p.get("error") or p.get("z_amp") is None:
                continue
            p["commit"] = meta["commit"]
            keys = [s for k, v in case["keys"] for s in ("--set", f"{k}={v}")]
            found.append((panel, output.parent, p, meta["scene"], base + keys))
    return found


def reference_command(scene, sets, p, cycles):
    return ([scene, "--f", repr(p["f"])] + sets +
            ["--set", f"run.start={p['start']}", "--set", f"run.block_cycles={cycles}",
             "--set", f"run.max_cycles={cycles}"])


def run(pdem, folder, arguments):
    if (folder / "cycles.csv").exists():
        return
    folder.parent.mkdir(parents=True, exist_ok=True)
    result = subprocess.run([pdem, "run"] + arguments + ["--out", str(folder)], capture_output=True, text=True,
                            cwd=ROOT)
    if result.returncode != 0:
        (folder.parent / (folder.name + ".error")).write_text(result.stderr)


def batch_mean(x, batches=10):
    size = len(x) // batches
    means = [sum(x[i * size:(i + 1) * size]) / size for i in range(batches)]
    m = sum(means) / batches
    return m, math.sqrt(sum((v - m) ** 2 for v in means) / (batches - 1) / batches)


def relative(value, reference_value):
    """value / reference_value - 1; 0 where both are 0 (a bed that dissipates nothing, the empty box)."""
    if reference_value == 0:
        return 0.0 if value == 0 else math.copysign(math.inf, value)
    return value / reference_value - 1


def in_errors(difference, error):
    """difference / error; 0 where both are 0."""
    if error == 0:
        return 0.0 if difference == 0 else math.copysign(math.inf, difference)
    return difference / error


def reference(folder, first):
    """Means of the cycles after `first`, and their batch-means standard errors."""
    rows = pdem_csv.read_rows(folder / "cycles.csv")
    rows = rows[first:]
    return (batch_mean([float(r["z_amp"]) for r in rows]),
            batch_mean([float(r["E_coll"]) + float(r["E_fric"]) for r in rows]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdem", required=True)
    parser.add_argument("--results", type=Path, default=ROOT / "paper/results")
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--panels", default="", help="comma-separated panels (folders of RESULTS/runs); all if empty")
    parser.add_argument("--points", type=int, default=0, help="check this many points drawn at random; all if 0")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--cycles", type=int, default=600)
    parser.add_argument("--from", dest="first", type=int, default=200)
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--report", type=Path)
    parser.add_argument("--no-run", action="store_true",
                        help="run no reference: report the points whose references DIR already holds")
    a = parser.parse_args()
    if not 10 <= a.cycles - a.first:
        parser.error(f"--cycles minus --from must leave at least 10 cycles (got {a.cycles} - {a.first})")
    points = measured_points(a.results, {p for p in a.panels.split(",") if p})
    if not points:
        parser.error(f"no measured points in {a.results}/runs for panels '{a.panels}'")
    if a.points:
        points = sorted(random.Random(a.seed).sample(points, min(a.points, len(points))),
                        key=lambda q: (q[0], q[2]["f"]))
    jobs = []
    for panel, _, p, scene, sets in points:
        command = reference_command(scene, sets, p, a.cycles)
        jobs.append((a.out / panel / hashlib.sha1(" ".join(command).encode()).hexdigest()[:10], command))
    if not a.no_run:
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            list(pool.map(lambda job: run(a.pdem, *job), jobs))

    commits = sorted({p["commit"] for _, _, p, _, _ in points})
    lines = ["# Points of the paper run against long references", "",
             f"`perf/check_full_run.py --results {a.results} --cycles {a.cycles} --from {a.first}` on "
             f"{platform.machine()}: {len(points)} points; each reference is the point's own command run for "
             f"{a.cycles} cycles without an early stop, its means over cycles {a.first + 1} to {a.cycles} "
             "(+- two batch-means standard errors, 10 batches). A `stationary` point passes within "
             f"{100 * REGULAR_Z:.0f} % in z_amp and {100 * REGULAR_E:.0f} % in E_grains; any other within two "
             "combined standard errors (`dev / 2se`, |value| <= 1).", "",
             "| panel | case | f (Hz) | stationarity | cycles | z_amp (mm) | reference | dev (%) | dev / 2se | "
             "E_grains (J) | reference | dev (%) | dev / 2se | passes |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    passed = checked = 0
    for (panel, _, p, _, sets), (folder, _) in zip(points, jobs):
        case = " ".join(s for s in sets if s != "--set")
        if not (folder / "cycles.csv").exists():
            missing = "reference failed" if (folder.parent / (folder.name + ".error")).exists() else "reference not run"
            lines.append(f"| {panel} | {case} | {p['f']:.4f} | {missing} | | | | | | | | | | |")
            continue
        (zr, zs), (er, es) = reference(folder, a.first)
        dz, de = relative(p["z_amp"], zr), relative(p["E_grains"], er)
        rz = in_errors(p["z_amp"] - zr, 2 * math.hypot(p["z_amp_sem"], zs))
        re = in_errors(p["E_grains"] - er, 2 * math.hypot(p["E_grains_sem"], es))
        if not p["converged"]:
            verdict = "flagged, not claimed"
        else:
            if p["stationarity"] == "stationary":
                ok = abs(dz) <= REGULAR_Z and abs(de) <= REGULAR_E
            else:
                ok = abs(rz) <= 1 and abs(re) <= 1
            checked += 1
            passed += ok
            verdict = "yes" if ok else "**no**"
        lines.append(f"| {panel} | {case} | {p['f']:.4f} | {p['stationarity']} | {p['cycles']} | "
                     f"{1e3 * p['z_amp']:.3f} | {1e3 * zr:.3f} +- {2e3 * zs:.3f} | {100 * dz:+.2f} | {rz:+.2f} | "
                     f"{p['E_grains']:.4f} | {er:.4f} +- {2 * es:.4f} | {100 * de:+.2f} | {re:+.2f} | "
                     f"{verdict} |")
    lines += ["", f"Passed: {passed} of the {checked} points the run calls converged (pdem of the run: {', '.join(commits)}; references by `{a.pdem}`)."]
    text = "\n".join(lines) + "\n"
    if a.report:
        a.report.write_text(text)
    print(text, end="")


if __name__ == "__main__":
    main()
