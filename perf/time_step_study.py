#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Run time against error for the time step: the paper's optimum damper at one
drive frequency, run to its stationary state (`pdem run`) at several time
steps and grain seeds. The reference is the smallest time step; the spread over
seeds (the bed is chaotic) says which differences are resolved at all.

    perf/time_step_study.py [--factors 0.25,0.5,1,2,3] [--seeds 1,2,3] [--f 15]

Factors multiply the automatic time step (1/25 of the elastic contact time of
two grains at 1 m/s). Writes perf/results/time-step-<UTC stamp>.md and prints
it. Runs the points one after another, so that each run's wall time is its own.
"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

def machine():
    """The processor's model name and the core count, as perf/run_benchmarks.sh reports them."""
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return f"{line.split(':', 1)[1].strip()} with {os.cpu_count()} cores"
    except OSError:
        pass
    return platform.machine()


def run_point(pdem, scene, frequency, dt, seed):
    command = [str(pdem), "run", str(scene), "--f", str(frequency), "--json", "--set", f"grains.seed={seed}"]
    if dt is not None:
        command += ["--set", f"run.dt={dt!r}"]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=3600)
    except (OSError, subprocess.TimeoutExpired) as error:
        return {"error": str(error)}
    if done.returncode != 0:
        return {"error": done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"}
    try:
        return json.loads(done.stdout)["points"][0]
    except (ValueError, KeyError, IndexError) as error:
        return {"error": f"unreadable output ({error})"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pdem", default=str(ROOT / "build" / "driver" / "pdem"))
    parser.add_argument("--scene", default=str(ROOT / "scenes" / "paper-optimum.toml"))
    parser.add_argument("--factors", default="0.25,0.5,1,2,3")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--f", type=float, default=15.0)
    args = parser.parse_args()
    factors = sorted(float(x) for x in args.factors.split(","))
    seeds = [int(x) for x in args.seeds.split(",")]

    automatic = run_point(args.pdem, args.scene, args.f, None, seeds[0])
    if "error" in automatic:
        sys.exit(f"time_step_study: the automatic run failed: {automatic['error']}")
    dt_auto = automatic["dt"]

    rows = []
    for factor in factors:
        points = [automatic if factor == 1.0 and seed == seeds[0] else
                  run_point(args.pdem, args.scene, args.f, factor * dt_auto, seed) for seed in seeds]
        errors = [p["error"] for p in points if "error" in p]
        good = [p for p in points if "error" not in p]
        print(f"factor {factor}: {len(good)} runs, {len(errors)} failed", file=sys.stderr)
        rows.append((factor, good, errors))

    def mean(points, key):
        return statistics.mean(p[key] for p in points)

    reference = rows[0][1]
    if not reference:
        sys.exit("time_step_study: every run at the smallest time step failed")
    z_ref = mean(reference, "z_amp")
    def dissipated(p):
        """Collisional and frictional losses per cycle (each includes its wall part)."""
        return p["E_coll"] + p["E_fric"]
    d_ref = statistics.mean(dissipated(p) for p in reference)

    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    commit = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    lines = [
        f"# Time step against error: `pdem run` of {pathlib.Path(args.scene).name} at {args.f:g} Hz",
        "",
        f"Machine: {machine()}, one thread per run, runs one after another. "
        f"Commit {commit}. Command: `perf/time_step_study.py --factors {args.factors} --seeds {args.seeds} "
        f"--f {args.f:g}`.",
        f"Automatic time step: {dt_auto * 1e6:.4f} us. Each row: the mean over the seeds {args.seeds} "
        "(the grains' initial lattice jitter), and in brackets the spread (max - min) over them.",
        "Differences are against the smallest time step's mean; they mean something only where they exceed "
        "the spread between seeds. The wall time is `wall_s`, the drive phase's (not the setup and settling); "
        "the residual is over the whole drive, W_base per cycle over the measured cycles.",
        "",
        "| dt / automatic | dt (us) | drive cycles | wall time of the drive (s) | z_amp (mm) | z_amp vs smallest dt | "
        "E_coll + E_fric per cycle (J) | vs smallest dt | abs(ledger residual) / (W_base x cycles) | "
        "not converged | failed runs |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for factor, good, errors in rows:
        failures = f"{len(errors)}: {errors[0].replace('|', '/')}" if errors else "0"
        if not good:
            lines.append(f"| {factor:g} | {factor * dt_auto * 1e6:.3f} | | | | | | | | | {failures} |")
            continue
        z = [p["z_amp"] * 1e3 for p in good]
        d = [dissipated(p) for p in good]
        residual = statistics.mean(abs(p["ledger_residual"]) / (p["W_base"] * p["cycles"]) for p in good)
        lines.append(
            f"| {factor:g} | {good[0]['dt'] * 1e6:.3f} | {mean(good, 'cycles'):.1f} | {mean(good, 'wall_s'):.1f} | "
            f"{statistics.mean(z):.3f} ({max(z) - min(z):.3f}) | {statistics.mean(z) / (z_ref * 1e3) - 1:+.2%} | "
            f"{statistics.mean(d):.3f} ({max(d) - min(d):.3f}) | {statistics.mean(d) / d_ref - 1:+.2%} | "
            f"{residual:.1e} | {sum(not p['converged'] for p in good)} | {failures} |")
    text = "\n".join(lines) + "\n"
    out = ROOT / "perf" / "results" / f"time-step-{stamp}.md"
    out.write_text(text)
    print(text)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
