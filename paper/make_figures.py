#!/usr/bin/python3
"""Every panel of the paper's Figs. 2 to 5 (Sanchez, Rosenthal, Pugnaloni,
"Universal response of optimal granular damping devices") from pdem, each as
a PNG and the CSV of what it plots, and summary.md with the numbers behind
the claims that paper/REPORT.md discusses.

Usage: make_figures.py [--quick] [--only PANELS] [--out DIR] [--jobs N] [--pdem PATH] [--slurm [--sbatch OPTIONS]]

The work is split into many small pdem runs (sweep shards, resonance searches
of one case, traces, the zero-restitution model), run --jobs at a time
(default: every core). A run whose output exists is not run again, so an
interrupted call resumes where it stopped (each run's folder is named by a
hash of its command line, so a changed setting never reuses another's
output); the shards of each sweep are then merged with `pdem merge`. To spread the work over machines, give each machine
the same --out on a shared disk (or copy the runs/ folders together): a run
is only started where its output is missing. --quick uses fewer frequencies,
dissipation values and heights and looser stationary tolerances, to finish in
minutes; the full run has the paper's resolution (at least 25 frequencies a
curve, 8 dissipation values a panel) and checks claim 6 with three seeds
(`--only claim6-seeds` runs that check alone, also with --quick). --only
makes just the panels named, and writes summary-NAMES.md. --slurm submits
the runs as Slurm job arrays instead (one run a task) and a job that,
after them, merges and draws (perf/slurm_check.sh tests it on a one-node
Slurm).

Run with Debian's /usr/bin/python3 (python3-matplotlib)."""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
# Scenes by their path in the repository, and every pdem run started in
# ROOT: a run's folder name (a hash of its command line) is then the same in
# every checkout, so that a full run can be resumed, in parts, anywhere.
OPTIMUM = "scenes/paper-optimum.toml"
TALL = "scenes/paper-tall.toml"
REFERENCE_GAMMA_N, REFERENCE_GAMMA_T = 3660.0, 10980.0
REFERENCE_KN = 4.02e9  # the scenes' k_n (N m^-3/2), Hertz's law for steel, E = 200 GPa
# The material-properties check: (Young's modulus / the reference's, mu).
MATERIALS = [(0.1, 0.3), (10.0, 0.3), (1.0, 0.1), (1.0, 0.5)]

FULL = {
    # 26 frequencies a curve, 0.25 Hz apart near the resonance (13 to 16 Hz);
    # Fig. 2a adds 1, 3 and 30 Hz for the paper's range of 0.5 to 30 Hz.
    "frf_frequencies": "5,7,9,10,11,12,12.5,13,13.5,13.75,14,14.25,14.5,14.75,15,15.25,15.5,15.75,16,16.5,17,18,20,22,25,28",
    "fig2a_frequencies": "1,3,5,7,9,10,11,12,12.5,13,13.5,13.75,14,14.25,14.5,14.75,15,15.25,15.5,15.75,16,16.5,17,18,20,22,25,28,30",
    "model_frequencies": "0.5:30:0.05",
    "fig2a_heights": [0.057, 0.12255, 0.19],
    "scan_heights": [0.06, 0.08, 0.10, 0.12255, 0.16, 0.22, 0.28],  # the model scans 16 heights
    "gamma_n": [0.0, 500.0, 1000.0, 2000.0, 3660.0, 5000.0, 7500.0, 10000.0],
    "gamma_t": [0.0, 1000.0, 2500.0, 5000.0, 7500.0, 10980.0, 15000.0, 20000.0],
    "counts": [10, 25, 50, 100],  # N = 250 is Fig. 3c's and 3d's runs
    # Every case's peak lies between 14 and 16 Hz; the search widens the
    # range where it does not, and resolves f_r to 0.05 Hz.
    "resonance": ["--df", "0.05", "--grid-points", "5", "--f", "13.5:16.5"],
    # The material-properties check: the optimum's FRF, closer near the peak.
    "material_frequencies": "5,10,12,13,13.5,14,14.5,15,15.5,16,17,20,25",
    # Claim 7: the bed traced from below the resonance to well above it.
    "trace_frequencies": [5.5, 14.5, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24],
    # Claim 6: the tall box at fixed frequencies on either side of its sharp peak.
    "tall_frequencies": "14.64,15.14",
    "points_per_shard": 2,
    # Every point at pdem's default stationarity settings (docs/stationarity.md).
    "settings": [],
}
QUICK = {
    "frf_frequencies": "6,13.5,14.5,15.5,21",  # 5 frequencies a curve, 3 of them near resonance
    "fig2a_frequencies": "6,13.5,14.5,15.5,21",
    "model_frequencies": "0.5:30:0.1",
    "fig2a_heights": [0.057, 0.12255, 0.19],
    "scan_heights": [0.06, 0.12255, 0.28],
    "gamma_n": [0.0, 10000.0],
    "gamma_t": [0.0, 20000.0],
    "counts": [10],  # N = 250 is Fig. 3c's and 3d's runs
    "resonance": ["--df", "0.5", "--grid-points", "3", "--f", "13.8:15.8"],
    "material_frequencies": "13.5,14.5,15.5",
    "trace_frequencies": [5.5, 14.5, 18, 21],
    "tall_frequencies": "14.9",
    "points_per_shard": 2,
    # Stationary to 5 % (2.5 times looser than pdem's default in z_amp and
    # the grains' energy), and at most 60 cycles: minutes, not hours. Points
    # that do not meet it are flagged, and drawn open.
    "settings": ["--set", "run.tolerance=0.05", "--set", "run.max_cycles=60"],
}
# Fig. 3a's (gamma_n, gamma_t) sets: the reference, friction only,
# collisions only, both large, and none; Fig. 3b's energies use the first three.
GAMMA_SETS = [(3660.0, 10980.0), (0.0, 10980.0), (3660.0, 0.0), (10000.0, 10000.0), (0.0, 0.0)]
TRACES = (("b", 5.5), ("c", 14.5), ("d", 21.0))
MODEL_SCAN_HEIGHTS = [0.06, 0.07, 0.08, 0.09, 0.10, 0.11, 0.12255, 0.13, 0.14, 0.15, 0.16, 0.18, 0.20, 0.22, 0.25, 0.28]
PANELS = ("fig2a", "fig2a-scan", "fig2b", "fig2c", "fig2d", "claim7", "fig3a", "fig3b", "fig3c", "fig3d", "fig4a", "fig4b",
          "fig5a", "fig5b", "fig5c", "claim6-seeds", "materials", "start-cost")


def number_list(values):
    return ",".join(repr(v) for v in values)


class Runner:
    """Runs pdem commands into folders under out/runs, skipping those done."""

    def __init__(self, pdem, out, jobs):
        self.pdem, self.out, self.jobs = pdem, out, jobs
        self.pending = []  # (folder, arguments, output file)
        self.sweeps = []  # (name, shard folders, merged folder, file)

    def folder(self, name, arguments):
        """runs/NAME/HASH: the hash of the command line, so that a changed
        setting never reuses the output of another."""
        digest = hashlib.sha1("\0".join(arguments[1:]).encode()).hexdigest()[:10]
        return self.out / "runs" / name / digest

    def add(self, name, arguments, output):
        folder = self.folder(name, arguments)
        if not (folder / output).exists():
            self.pending.append((folder, arguments + ["--out", str(folder)], output))
        return folder

    def add_sweep(self, name, arguments, points, resonance=False):
        """A sweep (or a resonance sweep) as shards of a few points (one case
        for resonance searches), merged when all are done."""
        output = "resonance.json" if resonance else "sweep.json"
        merged = self.folder(name, [self.pdem, "sweep"] + arguments) / "merged"
        shards = points if resonance else max(1, math.ceil(points / CONFIG["points_per_shard"]))
        folders = []
        for k in range(1, shards + 1):
            shard = ["--shard", f"{k}/{shards}", "--threads", "1"]
            folders.append(self.add(name, [self.pdem, "sweep"] + arguments + shard, output))
        self.sweeps.append((name, folders, merged, output))
        return merged / output

    def submit_slurm(self, rerun, sbatch):
        """Submits the pending runs as Slurm job arrays (one run a task, read
        from out/slurm/commands-STAMP.txt) and, after them, one job that reruns
        this script without --slurm: every run's output is then there, so it
        only merges the shards and draws (and runs again whatever a failed
        task left missing). Returns the final job's id."""
        folder = self.out / "slurm"
        folder.mkdir(parents=True, exist_ok=True)
        # A file per submission: tasks of an earlier one still read theirs by line.
        stamp = time.strftime("%Y%m%d-%H%M%S")
        commands = folder / f"commands-{stamp}.txt"
        with open(commands, "w") as handle:
            for run_folder, arguments, _ in self.pending:
                handle.write(shlex.join(["cd", str(ROOT)]) + " && " + shlex.join(["mkdir", "-p", str(run_folder.parent)])
                             + " && " + shlex.join(arguments) + "\n")
        array = folder / f"array-{stamp}.sh"
        array.write_text("#!/bin/bash\n# One pdem run of scripts/paper per array task: line OFFSET + SLURM_ARRAY_TASK_ID "
                         "of its commands file.\nset -euo pipefail\n"
                         f"line=$(( ${{OFFSET:-0}} + SLURM_ARRAY_TASK_ID ))\n"
                         f"eval \"$(sed -n \"${{line}}p\" {shlex.quote(str(commands))})\"\n")
        final = folder / f"figures-{stamp}.sh"
        final.write_text("#!/bin/bash\n# Merges the shards and draws the figures once every run is done.\n"
                         f"exec {shlex.join(rerun)}\n")

        def submit(arguments):
            result = subprocess.run(["sbatch", "--parsable"] + sbatch + arguments, capture_output=True, text=True)
            if result.returncode != 0:
                sys.exit(f"paper: sbatch failed ({result.returncode}): {result.stderr.strip()}")
            return result.stdout.strip().split(";")[0]

        jobs = []
        # Slurm's MaxArraySize is 1001 by default: arrays of at most 1000 tasks.
        for offset in range(0, len(self.pending), 1000):
            count = min(1000, len(self.pending) - offset)
            jobs.append(submit([f"--array=1-{count}", f"--export=ALL,OFFSET={offset}", "--job-name=pdem-paper",
                                f"--output={folder}/run-{offset}-%a.log", str(array)]))
        # afterany: a failed task must not leave the final job waiting for
        # ever; it then reruns what is missing itself, and says so.
        dependency = [f"--dependency=afterany:{':'.join(jobs)}"] if jobs else []
        figures = submit(dependency + ["--job-name=pdem-paper-figures", f"--output={folder}/figures.log", str(final)])
        print(f"paper: {len(self.pending)} runs submitted as Slurm job arrays {', '.join(jobs) or '(none)'}; "
              f"job {figures} merges and draws after them (log: {folder}/figures.log)", flush=True)
        return figures

    def run(self):
        started = time.time()
        total = len(self.pending)
        print(f"paper: {total} runs to do with {self.jobs} at a time", flush=True)

        def one(job):
            folder, arguments, output = job
            folder.parent.mkdir(parents=True, exist_ok=True)
            result = subprocess.run(arguments, capture_output=True, text=True, cwd=ROOT)
            if result.returncode != 0:
                raise RuntimeError(f"{' '.join(arguments)} failed ({result.returncode}):\n{result.stderr[-2000:]}")
            return folder

        done, failures = 0, []
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.jobs) as pool:
            # A failed run does not stop the others: their results are kept
            # for the next call, which retries only what is missing.
            for future in concurrent.futures.as_completed([pool.submit(one, job) for job in self.pending]):
                done += 1
                elapsed = time.time() - started
                try:
                    folder = future.result()
                    print(f"paper: [{done}/{total}] {folder.relative_to(self.out)} ({elapsed:.0f} s)", flush=True)
                except RuntimeError as error:
                    failures.append(str(error))
                    print(f"paper: [{done}/{total}] failed: {error}", flush=True)
        if failures:
            sys.exit(f"paper: {len(failures)} runs failed (above); run again to retry them")
        for name, folders, merged, output in self.sweeps:
            if not (merged / output).exists():
                arguments = [self.pdem, "merge"] + [str(f) for f in folders] + ["--out", str(merged)]
                subprocess.run(arguments, check=True, capture_output=True, text=True)
        return time.time() - started


def load(path):
    with open(path) as handle:
        return json.load(handle)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)


def sdof_ratio(mass, spring, dashpot, f):
    w = 2 * math.pi * f
    return math.sqrt((spring**2 + (dashpot * w) ** 2) / ((spring - mass * w * w) ** 2 + (dashpot * w) ** 2))


def save(fig, ax, path, legend=True):
    if legend:
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    ax.grid(True, alpha=0.3)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)


def by_case(points, key):
    groups = {}
    for p in points:
        groups.setdefault(p[key], []).append(p)
    for group in groups.values():
        group.sort(key=lambda p: p["f"])
    return groups


def analytic_lines(ax, f_min, f_max, amplitude, mass, grains, spring=21500.0, dashpot=7.6):
    fine = [f_min + (f_max - f_min) * k / 1000 for k in range(1001)]
    ax.plot(fine, [1e3 * amplitude * sdof_ratio(mass, spring, dashpot, f) for f in fine], "--", color="tab:orange",
            lw=1.2, label="empty enclosure (analytic)")
    if grains:
        ax.plot(fine, [1e3 * amplitude * sdof_ratio(mass + grains, spring, dashpot, f) for f in fine], "--",
                color="tab:brown", lw=1.2, label="M + m_p (analytic)")


def figure_2a(out, sweep):
    document = load(sweep)
    groups = by_case(document["points"], "enclosure.height")
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    analytic_lines(ax, 2.0, 28.0, 0.0045, 2.37, 0.0)
    rows = []
    for height, group in sorted(groups.items()):
        ax.plot([p["f"] for p in group], [1e3 * p["z_amp"] for p in group], "o-", ms=4, label=f"L_z = {height} m")
        rows += [[height, p["f"], p["z_amp"], p["z_amp_std"], p["converged"]] for p in group]
    ax.set_yscale("log")
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("z_max (mm)")
    ax.set_title("Fig. 2a: N = 250, three enclosure heights")
    save(fig, ax, out / "fig2a.png")
    write_csv(out / "fig2a.csv", ["L_z", "f", "z_amp", "z_amp_std", "converged"], rows)


def resonance_cases(path):
    return load(path)["cases"]


def figure_2a_scan(out, resonance, model):
    cases = sorted(resonance_cases(resonance), key=lambda c: c["enclosure.height"])
    model_cases = sorted(resonance_cases(model), key=lambda c: c["enclosure.height"])
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.errorbar([c["enclosure.height"] for c in cases], [1e3 * c["z_r"] for c in cases],
                yerr=[2e3 * c["z_r_std"] for c in cases], fmt="o-", ms=5, capsize=2, label="DEM, N = 250")
    ax.plot([c["enclosure.height"] for c in model_cases], [1e3 * c["z_r"] for c in model_cases], "k-", lw=1.2,
            label="zero-restitution model (z_amp)")
    ax.plot([c["enclosure.height"] for c in model_cases], [1e3 * c["z_amp_cycle_mean"] for c in model_cases], "k:",
            lw=1.2, label="model, cycle mean at its f_r")
    ax.axvline(0.12255, color="gray", ls=":", label="the paper's optimum, 0.12255 m")
    ax.set_xlabel("enclosure height L_z (m)")
    ax.set_ylabel("resonant amplitude z_r (mm)")
    ax.set_title("Fig. 2a, scan: z_r against L_z")
    save(fig, ax, out / "fig2a_scan.png")
    write_csv(out / "fig2a_scan.csv", ["L_z", "f_r", "f_r_uncertainty", "z_r", "z_r_std", "resolved"],
              [[c["enclosure.height"], c["f_r"], c["f_r_uncertainty"], c["z_r"], c["z_r_std"], c["resolved"]]
               for c in cases])
    write_csv(out / "fig2a_scan_model.csv", ["L_z", "clearance", "f_r", "z_r", "z_amp_cycle_mean", "period"],
              [[c["enclosure.height"], c["clearance"], c["f_r"], c["z_r"], c["z_amp_cycle_mean"], c["period"]]
               for c in model_cases])
    return cases, model_cases


def trace_rows(folder):
    with open(folder / "trace.csv") as handle:
        reader = csv.DictReader(handle)
        next(reader)  # the units line
        return [{k: float(v) for k, v in row.items()} for row in reader]


def figure_trace(out, folder, panel, f):
    rows = trace_rows(folder)
    t = [r["t"] - rows[0]["t"] for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, [1e3 * r["floor"] for r in rows], "k-", lw=1.5, label="floor and ceiling")
    ax.plot(t, [1e3 * r["ceiling"] for r in rows], "k-", lw=1.5)
    ax.fill_between(t, [1e3 * r["grain_bottom"] for r in rows], [1e3 * r["grain_top"] for r in rows],
                    color="tab:orange", alpha=0.5, label="grains: lowermost to uppermost centre")
    ax.plot(t, [1e3 * r["grain_centre_of_mass"] for r in rows], "r:", lw=1.5, label="grains' centre of mass")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("height (mm)")
    ax.set_title(f"Fig. 2{panel}: L_z = 0.12255 m, f = {f} Hz")
    save(fig, ax, out / f"fig2{panel}.png")
    write_csv(out / f"fig2{panel}.csv", ["t", "floor", "ceiling", "grain_bottom", "grain_top", "grain_centre_of_mass"],
              [[r["t"], r["floor"], r["ceiling"], r["grain_bottom"], r["grain_top"], r["grain_centre_of_mass"]]
               for r in rows])


def set_label(gamma_n, gamma_t):
    return f"gamma_n = {gamma_n:g}, gamma_t = {gamma_t:g}"


def fig3_groups(sweep):
    groups = {}
    for p in load(sweep)["points"]:
        groups.setdefault((p["contact.gamma_n"], p["contact.gamma_t"]), []).append(p)
    for group in groups.values():
        group.sort(key=lambda p: p["f"])
    return groups


def figure_3a(out, sweep, model):
    groups = fig3_groups(sweep)
    model_points = load(model)["points"]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    analytic_lines(ax, 2.0, 28.0, 0.0045, 2.37, 0.227)
    ax.plot([p["f"] for p in model_points], [1e3 * p["z_amp"] for p in model_points], "k-", lw=1.2,
            label="zero-restitution model (window half range)")
    ax.plot([p["f"] for p in model_points], [1e3 * p["z_amp_cycle_mean"] for p in model_points], "k:", lw=1.2,
            label="zero-restitution model (cycle mean, as the DEM)")
    rows = []
    for (gn, gt), marker in zip(GAMMA_SETS, "os^vD"):
        group = groups[(gn, gt)]
        ax.plot([p["f"] for p in group], [1e3 * p["z_amp"] for p in group], marker, ms=5, mfc="none",
                label=set_label(gn, gt))
        rows += [[gn, gt, p["f"], p["z_amp"], p["z_amp_std"], p["converged"], p["stored_change_ratio"]] for p in group]
    ax.set_yscale("log")
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("z_max (mm)")
    ax.set_title("Fig. 3a: L_z = 0.12255 m, N = 250")
    save(fig, ax, out / "fig3a.png")
    write_csv(out / "fig3a.csv", ["gamma_n", "gamma_t", "f", "z_amp", "z_amp_std", "converged", "stored_change_ratio"],
              rows)
    write_csv(out / "fig3a_model.csv", ["f", "z_amp", "z_amp_cycle_mean", "E_imp", "period", "impacts_floor",
                                        "impacts_ceiling"],
              [[p["f"], p["z_amp"], p["z_amp_cycle_mean"], p["E_imp"], p["period"], p["impacts_floor"],
                p["impacts_ceiling"]] for p in model_points])
    return groups, model_points


def figure_3b(out, groups, model_points):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot([p["f"] for p in model_points], [p["E_imp"] for p in model_points], "k-", lw=1.2,
            label="zero-restitution model (impacts)")
    colours = ["tab:blue", "tab:green", "tab:red"]
    rows = []
    for (gn, gt), colour in zip(GAMMA_SETS[:3], colours):
        group = groups[(gn, gt)]
        f = [p["f"] for p in group]
        short = f"{gn:g} / {gt:g}"
        ax.plot(f, [p["E_coll"] + p["E_fric"] for p in group], "o-", color=colour, ms=5, mfc="none",
                label=f"total, gamma_n / gamma_t = {short}")
        ax.plot(f, [p["E_fric"] for p in group], "s:", color=colour, ms=4, label=f"frictional, {short}")
        ax.plot(f, [p["E_coll"] for p in group], "^--", color=colour, ms=4, label=f"collisional, {short}")
        rows += [[gn, gt, p["f"], p["E_coll"], p["E_fric"], p["E_coll"] + p["E_fric"], p["E_dashpot"], p["W_base"]]
                 for p in group]
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("energy dissipated by the grains per cycle (J)")
    ax.set_title("Fig. 3b: energy per cycle by mode")
    save(fig, ax, out / "fig3b.png")
    write_csv(out / "fig3b.csv", ["gamma_n", "gamma_t", "f", "E_coll", "E_fric", "E_grains", "E_dashpot", "W_base"],
              rows)


def energy_at_resonance(out, name, resonance, key, title, fixed):
    cases = sorted(resonance_cases(resonance), key=lambda c: c[key])
    x = [c[key] for c in cases]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(x, [c["E_coll"] + c["E_fric"] for c in cases], "o-", color="black", ms=5, mfc="none", label="total")
    ax.plot(x, [c["E_fric"] for c in cases], "s:", color="tab:blue", ms=5, label="frictional")
    ax.plot(x, [c["E_coll"] for c in cases], "^--", color="tab:red", ms=5, label="collisional")
    ax.set_xlabel(f"{key.split('.')[1]} (kg m^-1/2 s^-1), {fixed}")
    ax.set_ylabel("energy dissipated per cycle at resonance (J)")
    ax.set_title(title)
    save(fig, ax, out / f"{name}.png")
    write_csv(out / f"{name}.csv", [key, "f_r", "f_r_uncertainty", "z_r", "z_r_std", "E_coll", "E_fric", "E_grains",
                                    "W_base", "converged", "stored_change_ratio"],
              [[c[key], c["f_r"], c["f_r_uncertainty"], c["z_r"], c["z_r_std"], c["E_coll"], c["E_fric"],
                c["E_coll"] + c["E_fric"], c["W_base"], c["converged"], c["stored_change_ratio"]] for c in cases])
    return cases


def figure_4(out, name, resonance, key, title, fixed, grains_250=None):
    """z_r against gamma per N at m_p = 0.227 kg. Where N = 250 is not among the
    counts run, its cases are Fig. 3c's or 3d's (grains_250): the
    same grains, since 250 grains of 0.227 kg are the paper's."""
    cases = resonance_cases(resonance)
    if grains_250 is not None:
        cases = cases + [dict(c, **{"grains.count": 250}) for c in grains_250]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    rows = []
    for count in sorted({c["grains.count"] for c in cases}):
        group = sorted([c for c in cases if c["grains.count"] == count], key=lambda c: c[key])
        ax.errorbar([c[key] for c in group], [1e3 * c["z_r"] for c in group], yerr=[2e3 * c["z_r_std"] for c in group],
                    fmt="o-", ms=4, capsize=2, label=f"N = {count}")
        rows += [[count, c[key], c["f_r"], c["z_r"], c["z_r_std"], c["resolved"]] for c in group]
    ax.set_xlabel(f"{key.split('.')[1]} (kg m^-1/2 s^-1), {fixed}")
    ax.set_ylabel("resonant amplitude z_r (mm)")
    ax.set_title(title)
    save(fig, ax, out / f"{name}.png")
    write_csv(out / f"{name}.csv", ["N", key, "f_r", "z_r", "z_r_std", "resolved"], rows)
    return cases


def spread(values):
    values = [v for v in values if v is not None]
    mean = sum(values) / len(values)
    return (max(values) - min(values)) / mean, mean


def summary(path, data, wall_s):
    """The numbers behind claims 1 to 7, for REPORT.md."""
    lines = [f"# Summary of a {'quick' if QUICK_RUN else 'full'} run", "",
             f"Wall time of the computations: {wall_s:.0f} s with {JOBS} jobs.", ""]
    if "scan" in data:
        scan, model_scan = data["scan"]
        best = min(scan, key=lambda c: c["z_r"])
        model_best = min(model_scan, key=lambda c: c["z_r"])
        lines += ["## Claim 1: optimum height", "",
                  "| L_z (m) | f_r (Hz) | z_r (mm) | 2 s.e. (mm) |", "|---|---|---|---|"]
        lines += [f"| {c['enclosure.height']} | {c['f_r']:.2f} | {1e3 * c['z_r']:.2f} | {2e3 * c['z_r_std']:.2f} |"
                  for c in sorted(scan, key=lambda c: c["enclosure.height"])]
        lines += ["", f"Smallest DEM z_r at L_z = {best['enclosure.height']} m ({1e3 * best['z_r']:.2f} mm); the "
                  f"zero-restitution model's smallest z_r at L_z = {model_best['enclosure.height']} m "
                  f"({1e3 * model_best['z_r']:.2f} mm, clearance {1e3 * model_best['clearance']:.1f} mm).", "",
                  "| L_z (m) | model clearance (mm) | model f_r (Hz) | model z_r (mm) | cycle mean at f_r (mm) | period |",
                  "|---|---|---|---|---|---|"]
        lines += [f"| {c['enclosure.height']} | {1e3 * c['clearance']:.1f} | {c['f_r']:.2f} | {1e3 * c['z_r']:.2f} | "
                  f"{1e3 * c['z_amp_cycle_mean']:.2f} | {c['period']} |" for c in model_scan]
        lines.append("")
    if "fig3" in data:
        lines += fig3_summary(data["fig3"], data["model"])
    if "traces" in data:
        lines += ["## Claim 7: the bed at 5.5, 14.5 and 21 Hz (Figs. 2b-d)", "",
                  "Heights above the floor over the traced cycles: the grains' centre of mass, and the spread from the",
                  "lowermost to the uppermost grain centre (a lumped mass keeps both nearly constant; a gas spreads).", "",
                  "| f (Hz) | centre of mass: min to max (mm) | spread: min to max (mm) | lowest grain centre: max (mm) |",
                  "|---|---|---|---|"]
        for f, rows in data["traces"]:
            com = [r["grain_centre_of_mass"] - r["floor"] for r in rows]
            band = [r["grain_top"] - r["grain_bottom"] for r in rows]
            low = [r["grain_bottom"] - r["floor"] for r in rows]
            lines.append(f"| {f} | {1e3 * min(com):.1f} to {1e3 * max(com):.1f} | {1e3 * min(band):.1f} to "
                         f"{1e3 * max(band):.1f} | {1e3 * max(low):.1f} |")
        lines.append("")
    lines += resonance_summary(data)
    path.write_text("\n".join(lines) + "\n")


def fig3_summary(groups, model):
    lines = []
    lines += ["## Claims 2 and 4: FRF at the optimum height", "",
              "| set | peak z_amp on the grid (mm) | at f (Hz) |", "|---|---|---|"]
    for gn, gt in GAMMA_SETS:
        peak = max(groups[(gn, gt)], key=lambda p: p["z_amp"])
        lines.append(f"| {set_label(gn, gt)} | {1e3 * peak['z_amp']:.2f} | {peak['f']} |")
    model_peak = max(model, key=lambda p: p["z_amp"])
    lines += [f"| zero-restitution model | {1e3 * model_peak['z_amp']:.2f} | {model_peak['f']:.2f} |", ""]
    frequencies = sorted({p["f"] for p in groups[GAMMA_SETS[0]]})
    lines += ["Per frequency: the spread (max - min) / mean over the four dissipative sets of z_amp and of the grains'",
              "energy per cycle; the model's z_amp (window half range), z_amp_cycle_mean and E_imp against the DEM",
              "means; the model's period (0: aperiodic):", "",
              "| f (Hz) | z_amp spread | energy spread | model z_amp / DEM | model cycle mean / DEM | model E_imp / DEM |"
              " period |", "|---|---|---|---|---|---|---|"]
    for f in frequencies:
        points = [next(p for p in groups[s] if p["f"] == f) for s in GAMMA_SETS[:4]]
        z_spread, z_mean = spread([p["z_amp"] for p in points])
        e_spread, e_mean = spread([p["E_coll"] + p["E_fric"] for p in points])
        nearest = min(model, key=lambda p: abs(p["f"] - f))
        lines.append(f"| {f} | {100 * z_spread:.1f} % | {100 * e_spread:.1f} % | {nearest['z_amp'] / z_mean:.3f} | "
                     f"{nearest['z_amp_cycle_mean'] / z_mean:.3f} | {nearest['E_imp'] / e_mean:.3f} | "
                     f"{nearest['period']} |")
    return lines + [""]


def resonance_summary(data):
    lines = ["## Claims 3 and 6: energy per cycle at resonance against gamma", ""]
    for name in ("fig3c", "fig3d", "fig5a", "fig5b", "claim6-seeds"):
        if name not in data:
            continue
        cases = data[name]
        key = "contact.gamma_t" if name in ("fig3d", "fig5b") else "contact.gamma_n"
        s, mean = spread([c["E_coll"] + c["E_fric"] for c in cases])
        seeded = "grains.seed" in cases[0]
        lines += [f"{name}: total grain dissipation at resonance {mean:.3f} J per cycle on average, spread {100 * s:.1f} %"
                  f" over {len(cases)} cases:", "",
                  "| gamma | seed | f_r (Hz) | f_r unc. | z_r (mm) | E_coll | E_fric | total | converged |",
                  "|---|---|---|---|---|---|---|---|---|"]
        lines += [f"| {c[key]:g} | {c['grains.seed'] if seeded else 1} | {c['f_r']:.2f} | {c['f_r_uncertainty']:.2f} | "
                  f"{1e3 * c['z_r']:.2f} | {c['E_coll']:.3f} | {c['E_fric']:.3f} | {c['E_coll'] + c['E_fric']:.3f} | "
                  f"{c['converged']} |" for c in sorted(cases, key=lambda c: (c[key], c.get("grains.seed", 1)))]
        lines.append("")
    lines += ["## Claim 5: z_r against gamma at m_p = 0.227 kg", ""]
    for name in ("fig4a", "fig4b"):
        if name not in data:
            continue
        key = "contact.gamma_n" if name == "fig4a" else "contact.gamma_t"
        lines += [f"{name}:", "", "| N | " + " | ".join(f"{key.split('.')[1]} = {g:g}" for g in
                                                        sorted({c[key] for c in data[name]})) + " | spread |",
                  "|---" * (len({c[key] for c in data[name]}) + 2) + "|"]
        for count in sorted({c["grains.count"] for c in data[name]}):
            group = sorted([c for c in data[name] if c["grains.count"] == count], key=lambda c: c[key])
            s, _ = spread([c["z_r"] for c in group])
            lines.append(f"| {count} | " + " | ".join(f"{1e3 * c['z_r']:.2f}" for c in group) + f" | {100 * s:.1f} % |")
        lines.append("")
    return lines


def main():
    global CONFIG, QUICK_RUN, JOBS
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer points and looser tolerances (minutes)")
    parser.add_argument("--out", type=Path, help="output folder (default paper/results or paper/results-quick)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="pdem runs at a time (default: cores)")
    parser.add_argument("--pdem", default=str(ROOT / "build" / "driver" / "pdem"), help="the pdem executable")
    parser.add_argument("--only", help=f"a comma-separated list of panels to make: {', '.join(PANELS)}")
    parser.add_argument("--slurm", action="store_true",
                        help="submit the runs as Slurm job arrays and a job that then merges and draws, and return")
    parser.add_argument("--sbatch", default="",
                        help="more sbatch options for every job, as one string: --sbatch='--partition=NAME' (with --slurm)")
    args = parser.parse_args()
    QUICK_RUN, JOBS = args.quick, args.jobs
    CONFIG = QUICK if args.quick else FULL
    out = (args.out or ROOT / "paper" / ("results-quick" if args.quick else "results")).resolve()
    out.mkdir(parents=True, exist_ok=True)
    if not Path(args.pdem).exists():
        sys.exit(f"paper: no pdem at {args.pdem}: build it first (scripts/build)")
    runner = Runner(args.pdem, out, args.jobs)
    settings = CONFIG["settings"]
    frf = CONFIG["frf_frequencies"]
    resonance = ["--resonance"] + CONFIG["resonance"]
    gamma_n, gamma_t = CONFIG["gamma_n"], CONFIG["gamma_t"]
    counts = CONFIG["counts"]

    wanted = set(args.only.split(",")) if args.only else None
    unknown = (wanted or set()) - set(PANELS)
    if unknown:
        sys.exit(f"paper: --only takes {', '.join(PANELS)} (got {', '.join(sorted(unknown))})")

    def want(name):
        return wanted is None or name in wanted

    def count(frequencies):
        """pdem's own reading of a frequency list (a:b:step), for the shard counts."""
        listed = subprocess.run([args.pdem, "model", "sdof", "--f", frequencies, "--json"], check=True,
                                capture_output=True, text=True)
        return len(json.loads(listed.stdout)["points"])

    frf_count = count(frf)
    runs = {}
    if want("fig2a"):
        heights = CONFIG["fig2a_heights"]
        runs["fig2a"] = runner.add_sweep("fig2a", [OPTIMUM, "--f", CONFIG["fig2a_frequencies"], "--grid",
                                                   f"enclosure.height={number_list(heights)}"] + settings,
                                         count(CONFIG["fig2a_frequencies"]) * len(heights))
    if want("fig2a-scan"):
        runs["fig2a-scan"] = runner.add_sweep("fig2a-scan", [OPTIMUM, "--grid",
                                                             f"enclosure.height={number_list(CONFIG['scan_heights'])}"]
                                              + resonance + settings, len(CONFIG["scan_heights"]), resonance=True)
        # The zero-restitution model's z_r at many heights (it is cheap), the clearance above each settled bed.
        runs["fig2a-scan-model"] = runner.add(
            "fig2a-scan-model", [args.pdem, "sweep", OPTIMUM, "--resonance", "--model", "zero-restitution",
                                 "--grid", f"enclosure.height={number_list(MODEL_SCAN_HEIGHTS)}"], "resonance.json") \
            / "resonance.json"
    # Figs. 2b-d and claim 7's traces: one stationary state each, --cycles recorded.
    if want("fig2b") or want("fig2c") or want("fig2d") or want("claim7"):
        frequencies = sorted(set(CONFIG["trace_frequencies"] if want("claim7") else [])
                             | {f for panel, f in TRACES if want(f"fig2{panel}")})
        runs["traces"] = {f: runner.add("trace", [args.pdem, "trace", OPTIMUM, "--f", repr(f), "--cycles", "3"]
                                        + settings, "trace.csv") for f in frequencies}
    if want("fig3a") or want("fig3b") or want("materials") or want("start-cost"):
        runs["fig3a"] = runner.add_sweep("fig3a", [OPTIMUM, "--f", frf,
                                                   "--zip", f"contact.gamma_n={number_list([s[0] for s in GAMMA_SETS])}",
                                                   "--zip", f"contact.gamma_t={number_list([s[1] for s in GAMMA_SETS])}"]
                                         + settings, frf_count * len(GAMMA_SETS))
        runs["model"] = runner.add("model", [args.pdem, "model", "zero-restitution", OPTIMUM, "--f",
                                             CONFIG["model_frequencies"]], "model.json") / "model.json"
    if want("start-cost"):
        # Item 2's measurement: Fig. 3a's reference set from the zero-restitution start.
        runs["start-cost"] = runner.add_sweep("start-cost", [OPTIMUM, "--f", frf, "--set", "run.start=zero-restitution"]
                                              + settings, frf_count)
    if want("materials"):
        # Young's modulus x0.1 and x10 (k_n follows, as Hertz's law has it:
        # the scene gives k_n for E = 200 GPa) and friction coefficients 0.1
        # and 0.5, gamma_n and gamma_t held at the reference values.
        kn = [REFERENCE_KN * m for m, _ in MATERIALS]
        mu = [u for _, u in MATERIALS]
        runs["materials"] = runner.add_sweep("materials", [OPTIMUM, "--f", CONFIG["material_frequencies"],
                                                           "--zip", f"contact.kn={number_list(kn)}",
                                                           "--zip", f"contact.mu={number_list(mu)}"] + settings,
                                             count(CONFIG["material_frequencies"]) * len(MATERIALS))
        if not QUICK_RUN:
            runs["materials-resonance"] = runner.add_sweep(
                "materials-resonance", [OPTIMUM, "--zip", f"contact.kn={number_list([REFERENCE_KN] + kn)}",
                                        "--zip", f"contact.mu={number_list([0.3] + mu)}"] + resonance + settings,
                len(MATERIALS) + 1, resonance=True)
    against = {"fig3c": (OPTIMUM, "contact.gamma_n", gamma_n), "fig3d": (OPTIMUM, "contact.gamma_t", gamma_t),
               "fig5a": (TALL, "contact.gamma_n", gamma_n), "fig5b": (TALL, "contact.gamma_t", gamma_t)}
    # Without N = 250 among the counts, Fig. 4 takes it from Figs. 3c and 3d.
    needed_by_fig4 = {"fig3c": "fig4a", "fig3d": "fig4b"} if 250 not in counts else {}
    for name, (scene, key, values) in against.items():
        if want(name) or (name in needed_by_fig4 and want(needed_by_fig4[name])):
            runs[name] = runner.add_sweep(name, [scene, "--grid", f"{key}={number_list(values)}"] + resonance
                                          + settings, len(values), resonance=True)
    if want("fig5c"):
        # Claim 6 at fixed frequencies: the tall box's energy against each gamma.
        tall_count = count(CONFIG["tall_frequencies"])
        for name, key, values in (("fig5c-n", "contact.gamma_n", gamma_n), ("fig5c-t", "contact.gamma_t", gamma_t)):
            runs[name] = runner.add_sweep(name, [TALL, "--f", CONFIG["tall_frequencies"], "--grid",
                                                 f"{key}={number_list(values)}"] + settings, tall_count * len(values))
        # and the bed's expansion there: a trace at the lowest, reference and highest gamma_n.
        f_tall = float(CONFIG["tall_frequencies"].split(",")[0])
        runs["fig5c-traces"] = {g: runner.add("trace-tall", [args.pdem, "trace", TALL, "--f", repr(f_tall), "--cycles", "3",
                                                             "--set", f"contact.gamma_n={g!r}"] + settings, "trace.csv")
                                for g in sorted({gamma_n[0], REFERENCE_GAMMA_N, gamma_n[-1]})}
    if (wanted is None and not QUICK_RUN) or (wanted and "claim6-seeds" in wanted):
        # Claim 6's check: the tall box at two gamma_n with three seeds each.
        runs["claim6-seeds"] = runner.add_sweep("claim6-seeds", [TALL, "--grid", "contact.gamma_n=3660,10000",
                                                                 "--grid", "grains.seed=1,2,3"] + resonance + settings,
                                                6, resonance=True)
    fixed_mass = ["--set", "grains.total_mass=0.227", "--grid", f"grains.count={number_list(counts)}"]
    for name, key, values in (("fig4a", "contact.gamma_n", gamma_n), ("fig4b", "contact.gamma_t", gamma_t)):
        if want(name):
            runs[name] = runner.add_sweep(name, [OPTIMUM] + fixed_mass + ["--grid", f"{key}={number_list(values)}"]
                                          + resonance + settings, len(counts) * len(values), resonance=True)
    if args.slurm:
        rerun = [sys.executable, str(Path(__file__).resolve())] + [a for a in sys.argv[1:] if a != "--slurm"]
        # The final job must not submit again, nor take --sbatch's value for a panel list.
        if "--sbatch" in rerun:
            i = rerun.index("--sbatch")
            del rerun[i:i + 2]
        rerun = [a for a in rerun if not a.startswith("--sbatch=")]
        runner.submit_slurm(rerun + ["--out", str(out), "--pdem", str(Path(args.pdem).resolve())],
                            shlex.split(args.sbatch))
        return
    wall_s = runner.run()

    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    data = {}
    if "fig2a" in runs:
        figure_2a(figures, runs["fig2a"])
    if "fig2a-scan" in runs:
        data["scan"] = figure_2a_scan(figures, runs["fig2a-scan"], runs["fig2a-scan-model"])
    for panel, f in TRACES:
        if f"fig2{panel}" in runs:
            figure_trace(figures, runs[f"fig2{panel}"], panel, f)
            data.setdefault("traces", []).append((f, trace_rows(runs[f"fig2{panel}"])))
    if "fig3a" in runs:
        data["fig3"], data["model"] = figure_3a(figures, runs["fig3a"], runs["model"])
        figure_3b(figures, data["fig3"], data["model"])
    titles = {"fig3c": ("Fig. 3c: at resonance, N = 250", "gamma_t = 10980"),
              "fig3d": ("Fig. 3d: at resonance, N = 250", "gamma_n = 3660"),
              "fig5a": ("Fig. 5a: tall enclosure (L_z = 0.282 m), at resonance", "gamma_t = 10980"),
              "fig5b": ("Fig. 5b: tall enclosure (L_z = 0.282 m), at resonance", "gamma_n = 3660")}
    for name, (title, fixed) in titles.items():
        if name in runs:
            data[name] = energy_at_resonance(figures, name, runs[name], against[name][1], title, fixed)
    reuse_250 = 250 not in counts
    for name, key, fixed, same in (("fig4a", "contact.gamma_n", "gamma_t = 10980", "fig3c"),
                                   ("fig4b", "contact.gamma_t", "gamma_n = 3660", "fig3d")):
        if name in runs:
            data[name] = figure_4(figures, name, runs[name], key, f"Fig. {name[3:]}: m_p = 0.227 kg", fixed,
                                  data.get(same) if reuse_250 else None)
    if "claim6-seeds" in runs:
        data["claim6-seeds"] = resonance_cases(runs["claim6-seeds"])
    summary(out / (f"summary-{'-'.join(sorted(wanted))}.md" if wanted else "summary.md"), data, wall_s)
    print(f"paper: figures in {figures}, numbers in {out}/summary*.md")


if __name__ == "__main__":
    main()
