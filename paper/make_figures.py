#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Every panel of the paper's Figs. 2 to 5 (Sanchez, Rosenthal, Pugnaloni,
"Universal response of optimal granular damping devices") from pdem, and the
checks the paper states without a figure (claim 7's traces from 15 to 24 Hz,
the tall box at fixed frequencies, other grain materials), each as a PNG and
the CSV of what it plots; then paper/write_report.py writes the report from
those CSVs.

Usage: make_figures.py [--quick] [--only PANELS] [--out DIR] [--jobs N] [--pdem PATH] [--slurm [--sbatch OPTIONS]]

The work is split into many small pdem runs (sweep shards, resonance searches
of one case, traces, the zero-restitution model), run --jobs at a time
(default: every core), each started in the repository's root. A run whose
output exists is not run again, so an interrupted call resumes where it
stopped, and a full run can be done in parts (each run's folder is named by
a hash of its command line, the same in every checkout, so a changed
setting never reuses another's output). The shards of each sweep are then
merged with `pdem merge`. To spread the work over machines, give each
machine the same --out on a shared disk (or copy the runs/ folders
together): a run is only started where its output is missing. Each call
appends its wall time and machine to out/parts.csv.

The full run uses pdem's default stationarity settings and resolves f_r to
0.05 Hz; --quick uses fewer frequencies, dissipation values and heights, a
5 % tolerance and at most 60 cycles a point, to finish in minutes. --only
makes just the panels named (the report holds every panel drawn in out so
far). --slurm submits the runs as Slurm job arrays instead (one run a task)
and a job that, after them, merges and draws (perf/slurm_check.sh tests it
on a one-node Slurm).

Run with Debian's /usr/bin/python3 (python3-matplotlib)."""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.lines  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "perf"))
import pdem_csv  # noqa: E402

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
    # 26 frequencies a curve, 0.25 Hz apart near the resonance (13.5 to 16 Hz);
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
    # 4 frequencies a curve, 3 of them near resonance (a point costs in
    # proportion to its cycles' length: low frequencies are the dearest).
    "frf_frequencies": "12,14.5,15.5,21",
    "fig2a_frequencies": "13.5,15,21",
    "model_frequencies": "0.5:30:0.1",
    "fig2a_heights": [0.057, 0.12255, 0.19],
    "scan_heights": [0.06, 0.12255, 0.28],
    "gamma_n": [0.0, 10000.0],
    "gamma_t": [0.0, 20000.0],
    "counts": [10],  # N = 250 is Fig. 3c's and 3d's runs
    # f_r from the parabola through a 3-point grid, 1 Hz apart.
    "resonance": ["--df", "1.0", "--grid-points", "3", "--f", "13.8:15.8"],
    "material_frequencies": "14.5",
    "trace_frequencies": [5.5, 14.5, 18, 21],
    "tall_frequencies": "14.9",
    "points_per_shard": 2,
    # Stationary to 5 % (5 times looser than pdem's default in z_amp and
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


def cpu_model():
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def number_list(values):
    return ",".join(repr(v) for v in values)


class Runner:
    """Runs pdem commands into folders under out/runs, skipping those done."""

    def __init__(self, pdem, out, jobs, commit):
        self.pdem, self.out, self.jobs, self.commit = pdem, out, jobs, commit
        self.pending = []  # (folder, arguments, output file)
        self.sweeps = []  # (name, shard folders, merged folder, file)

    def folder(self, name, arguments):
        """runs/NAME/HASH: the hash of the command line, so that a changed
        setting never reuses the output of another."""
        digest = hashlib.sha1("\0".join(arguments[1:]).encode()).hexdigest()[:10]
        return self.out / "runs" / name / digest

    def add(self, name, arguments, output, stdout=False):
        """A run into its folder, unless its output is there; with stdout,
        the output is what the run prints (its --json document)."""
        folder = self.folder(name, arguments)
        if not (folder / output).exists():
            self.pending.append((folder, arguments + ["--out", str(folder)], output, stdout))
        elif load(folder / output)["meta"]["commit"] != self.commit:
            # A run is reused only from the same pdem: the parts of one run
            # must all come from one commit.
            sys.exit(f"paper: {folder / output} was made by pdem {load(folder / output)['meta']['commit']}, and "
                     f"{self.pdem} is {self.commit}: run with that pdem, or remove {self.out / 'runs'} to start over")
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
            for run_folder, arguments, output, stdout in self.pending:
                target = shlex.quote(str(run_folder / output))
                # As Runner.run does: a --json document kept from stdout (held
                # beside the folder, which pdem creates, until the run ends),
                # and a failed run's output set aside for the final job to redo.
                part = shlex.quote(str(run_folder.parent / f"{run_folder.name}.{output}.part"))
                keep = f" > {part} && mv {part} {target}" if stdout else ""
                handle.write(shlex.join(["cd", str(ROOT)]) + " && " + shlex.join(["mkdir", "-p", str(run_folder.parent)])
                             + " && { " + shlex.join(arguments) + keep + f"; }} || {{ [ -e {target} ] && mv {target} "
                             f"{target}.failed; exit 1; }}\n")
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
        """Runs what is pending, logs the call in out/parts.csv, then merges
        each sweep's shards."""
        started = time.time()
        total = len(self.pending)
        print(f"paper: {total} runs to do with {self.jobs} at a time", flush=True)

        def one(job):
            folder, arguments, output, stdout = job
            folder.parent.mkdir(parents=True, exist_ok=True)
            result = subprocess.run(arguments, capture_output=True, text=True, cwd=ROOT)
            if result.returncode != 0:
                # pdem writes a sweep whose point failed, then exits 1: set
                # it aside, so that the next call runs it again.
                if (folder / output).exists():
                    (folder / output).replace(folder / f"{output}.failed")
                raise RuntimeError(f"{' '.join(arguments)} failed ({result.returncode}):\n{result.stderr[-2000:]}")
            if stdout:
                (folder / output).write_text(result.stdout)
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
        wall_s = time.time() - started
        if total:
            # Each call's share of the computation, for the run's cost: a full
            # run is done in parts, on whatever machines resume it.
            log = self.out / "parts.csv"
            new_log = not log.exists()
            with open(log, "a", newline="") as handle:
                writer = csv.writer(handle)
                if new_log:
                    writer.writerow(["finished_utc", "runs_done", "runs_failed", "jobs", "wall_s", "cpu", "host_cores"])
                writer.writerow([time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), total - len(failures),
                                 len(failures), self.jobs, f"{wall_s:.0f}", cpu_model(), os.cpu_count()])
        if failures:
            sys.exit(f"paper: {len(failures)} runs failed (above); run again to retry them")
        for name, folders, merged, output in self.sweeps:
            if not (merged / output).exists():
                arguments = [self.pdem, "merge"] + [str(f) for f in folders] + ["--out", str(merged)]
                subprocess.run(arguments, check=True, capture_output=True, text=True)


def load(path):
    with open(path) as handle:
        return json.load(handle)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)


# What every figure's CSV holds of a point, and of a resonance case: the
# value, its uncertainty (*_error: one standard error, the
# correlation-corrected standard error of the mean and the transient the
# point reports left, in quadrature), how the point ended, the tolerance it
# was run to and the pdem commit that ran it. Missing values are nan.
POINT_COLUMNS = ["f", "z_amp", "z_amp_error", "z_amp_std", "E_coll", "E_coll_error", "E_fric", "E_fric_error", "E_grains",
                 "E_grains_error", "E_dashpot", "W_base", "cycles", "measured_cycles", "start", "stationarity",
                 "converged", "tolerance", "commit"]
CASE_COLUMNS = ["f_r", "f_r_uncertainty", "resolved", "noise_limited", "z_r", "z_r_std", "E_grains_r", "E_grains_r_std",
                "E_coll", "E_coll_error", "E_fric", "E_fric_error", "stationarity", "converged", "evaluations",
                "search_cycles", "tolerance", "commit"]


def known(value):
    return float("nan") if value is None else value


def error(p, name):
    """One standard error of a point's field: its s.e.m. and its transient left, in quadrature."""
    return math.hypot(known(p.get(f"{name}_sem")), known(p.get(f"{name}_transient")))


def channel_error(p, name):
    """A channel's (E_coll's, E_fric's) standard error: its own s.e.m. and its
    share of the grains' transient, in quadrature (as pdem check takes it)."""
    share = p[name] / p["E_grains"] if p["E_grains"] else 0.0
    return math.hypot(known(p.get(f"{name}_sem")), share * known(p.get("E_grains_transient")))


def point_row(p):
    return [p["f"], p["z_amp"], error(p, "z_amp"), p["z_amp_std"], p["E_coll"], channel_error(p, "E_coll"), p["E_fric"],
            channel_error(p, "E_fric"), p["E_grains"], error(p, "E_grains"), p["E_dashpot"], p["W_base"], p["cycles"],
            p["measured_cycles"], p["start"], p["stationarity"], p["converged"], p["tolerance"], p["commit"]]


def case_row(c):
    return [c["f_r"], known(c["f_r_uncertainty"]), c["resolved"], c["noise_limited"], c["z_r"], c["z_r_std"],
            c["E_grains_r"], known(c["E_grains_r_std"]), c["E_coll"], channel_error(c, "E_coll"), c["E_fric"],
            channel_error(c, "E_fric"), c["stationarity"], c["converged"], c["evaluations"],
            sum(p["cycles"] for p in c["points"]), c["tolerance"], c["commit"]]


def provenance(document, rows):
    """Each point or case with the commit and tolerance of the run it came from."""
    for row in rows:
        row["commit"] = document["meta"]["commit"]
        row["tolerance"] = document["meta"]["scene_resolved"]["run"]["tolerance"]
    return rows


def sweep_points(path):
    """The points of a sweep; a point whose run failed (its `error`) is left out."""
    document = load(path)
    return provenance(document, [p for p in document["points"] if not p.get("error")])


def resonance_cases(path):
    """The cases of a resonance sweep; a case whose search failed is left out."""
    document = load(path)
    return provenance(document, [c for c in document["cases"] if not c.get("error") and c.get("f_r") is not None])


def sdof_ratio(mass, spring, dashpot, f):
    w = 2 * math.pi * f
    return math.sqrt((spring**2 + (dashpot * w) ** 2) / ((spring - mass * w * w) ** 2 + (dashpot * w) ** 2))


# Data series take these colours in turn; the reference lines are black and greys.
COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown", "tab:cyan", "tab:olive"]
# The grains' dissipation channels keep one colour in every figure.
CHANNELS = (("total", "E_grains", "tab:blue", "o", "-"), ("frictional", "E_fric", "tab:green", "s", ":"),
            ("collisional", "E_coll", "tab:red", "^", "--"))
MARKERS = "os^vDP<>"
F_RANGE = (0.5, 30.0)  # the paper's frequency axis
Z_LABEL = "z_max (mm): each cycle's half range, mean"
E_LABEL = "energy the grains dissipate per cycle (J)"


def save(fig, path, axes, beside=None):
    """One legend for the figure, of the first panel's series and of what
    open markers mean, to the right of the panel `beside` (default the
    first; the last where panels stand side by side)."""
    for ax in axes:
        ax.grid(True, alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    handles.append(matplotlib.lines.Line2D([], [], ls="none", marker="o", mfc="none", color="gray"))
    labels.append("open marker: not stationary within run.max_cycles (flagged)")
    (beside or axes[0]).legend(handles, labels, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                               borderaxespad=0.0)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)


def plot_points(ax, x, y, yerr, accepted, colour, marker, label, scale=1.0, line="-", dx=0.0):
    """A series with two-standard-error bars: accepted points filled, the
    flagged ones open; dx shifts it sideways, so that series at the same x
    stay apart."""
    x = [v + dx for v in x]
    ax.plot(x, [scale * v for v in y], line, color=colour, lw=0.8, alpha=0.6)
    for filled in (True, False):
        chosen = [k for k in range(len(x)) if bool(accepted[k]) == filled]
        if not chosen:
            continue
        ax.errorbar([x[k] for k in chosen], [scale * y[k] for k in chosen], yerr=[2 * scale * yerr[k] for k in chosen],
                    fmt=marker, ms=4.5, capsize=2, color=colour, mfc=colour if filled else "none",
                    label=label if filled or not any(accepted) else None, elinewidth=0.8)


def analytic_lines(ax, amplitude, mass, grains, spring=21500.0, dashpot=7.6):
    fine = [F_RANGE[0] + (F_RANGE[1] - F_RANGE[0]) * k / 2000 for k in range(2001)]
    ax.plot(fine, [1e3 * amplitude * sdof_ratio(mass, spring, dashpot, f) for f in fine], "--", color="0.55", lw=1.1,
            label="empty enclosure, M (exact)")
    if grains:
        ax.plot(fine, [1e3 * amplitude * sdof_ratio(mass + grains, spring, dashpot, f) for f in fine], "-.",
                color="0.3", lw=1.1, label="M + m_p, grains as a lumped mass (exact)")


def frf_axes(ax):
    ax.set_yscale("log")
    ax.set_xlim(*F_RANGE)
    ax.set_xlabel("drive frequency f (Hz)")


def figure_2a(out, sweep):
    points = sweep_points(sweep)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    analytic_lines(ax, 0.0045, 2.37, 0.0)
    rows = []
    for k, (height, group) in enumerate(sorted(by_case(points, "enclosure.height").items())):
        plot_points(ax, [p["f"] for p in group], [p["z_amp"] for p in group], [error(p, "z_amp") for p in group],
                    [p["converged"] for p in group], COLOURS[k], MARKERS[k], f"DEM, L_z = {height} m", scale=1e3)
        rows += [[height] + point_row(p) for p in group]
    frf_axes(ax)
    ax.set_ylabel(Z_LABEL, fontsize=8)
    ax.set_title("Fig. 2a: N = 250 at three enclosure heights")
    save(fig, out / "fig2a.png", [ax])
    write_csv(out / "fig2a.csv", ["L_z"] + POINT_COLUMNS, rows)


def figure_2a_scan(out, resonance, model):
    cases = resonance_cases(resonance)
    cases.sort(key=lambda c: c["enclosure.height"])
    model_cases = sorted(load(model)["cases"], key=lambda c: c["enclosure.height"])
    fig, (ax, below) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    heights = [c["enclosure.height"] for c in cases]
    plot_points(ax, heights, [c["z_r"] for c in cases], [c["z_r_std"] for c in cases], [c["converged"] for c in cases],
                COLOURS[0], "o", "DEM, N = 250 (z_r at f_r)", scale=1e3)
    ax.plot([c["enclosure.height"] for c in model_cases], [1e3 * c["z_r"] for c in model_cases], "k-", lw=1.2,
            label="zero-restitution model: z_r, the window's half range")
    ax.plot([c["enclosure.height"] for c in model_cases], [1e3 * c["z_amp_cycle_mean"] for c in model_cases], "k:",
            lw=1.2, label="zero-restitution model: mean of each cycle's half range at its f_r")
    for a in (ax, below):
        a.axvline(0.12255, color="0.6", ls=":", lw=1)
    ax.set_ylabel("resonant amplitude z_r (mm)")
    ax.set_title("Fig. 2a: the resonant amplitude against the enclosure height")
    plot_points(below, heights, [c["f_r"] for c in cases], [known(c["f_r_uncertainty"]) / 2 for c in cases],
                [c["converged"] for c in cases], COLOURS[0], "o", None)
    below.set_ylabel("f_r (Hz)")
    below.set_xlabel("enclosure height L_z (m); dotted: the paper's optimum, 0.12255 m")
    save(fig, out / "fig2a_scan.png", [ax, below])
    write_csv(out / "fig2a_scan.csv", ["L_z"] + CASE_COLUMNS, [[c["enclosure.height"]] + case_row(c) for c in cases])
    write_csv(out / "fig2a_scan_model.csv", ["L_z", "clearance", "f_r", "z_r", "z_amp_cycle_mean", "period"],
              [[c["enclosure.height"], c["clearance"], c["f_r"], c["z_r"], c["z_amp_cycle_mean"], c["period"]]
               for c in model_cases])


def by_case(points, key):
    groups = {}
    for p in points:
        groups.setdefault(p[key], []).append(p)
    for group in groups.values():
        group.sort(key=lambda p: p["f"])
    return groups


def load_trace(folder):
    """A trace's samples (trace.csv) and how it ended (its --json document:
    whether the point was stationary before the recording, the commit)."""
    rows = [{k: float(v) for k, v in row.items()} for row in pdem_csv.read_rows(folder / "trace.csv")]
    document = load(folder / "trace.json")
    return {"rows": rows, "f": document["f"], "converged": document["converged"], "commit": document["meta"]["commit"]}


def figure_trace(out, trace, panel, f):
    rows = trace["rows"]
    t = [r["t"] for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, [1e3 * r["floor"] for r in rows], "k-", lw=1.5, label="floor and ceiling")
    ax.plot(t, [1e3 * r["ceiling"] for r in rows], "k-", lw=1.5)
    ax.fill_between(t, [1e3 * r["grain_bottom"] for r in rows], [1e3 * r["grain_top"] for r in rows],
                    color="tab:orange", alpha=0.5, label="grains: lowest to highest centre")
    ax.plot(t, [1e3 * r["grain_centre_of_mass"] for r in rows], "r:", lw=1.5, label="grains' centre of mass")
    state = "stationary" if trace["converged"] else "NOT stationary within run.max_cycles"
    ax.set_xlabel(f"time since the recording began (s); the point was {state}")
    ax.set_ylabel("height (mm)")
    ax.set_title(f"Fig. 2{panel}: L_z = 0.12255 m, f = {f} Hz")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    fig.savefig(out / f"fig2{panel}.png", dpi=130, bbox_inches="tight")
    plt.close(fig)
    write_csv(out / f"fig2{panel}.csv", ["t", "floor", "ceiling", "grain_bottom", "grain_top", "grain_centre_of_mass"],
              [[r["t"], r["floor"], r["ceiling"], r["grain_bottom"], r["grain_top"], r["grain_centre_of_mass"]]
               for r in rows])


def expansion(trace):
    """The bed's state over a trace, in mm: the spread from its lowest to
    its highest grain centre (mean and maximum over the recording) and its
    centre of mass above the floor (mean and maximum). A bed that moves as a
    lumped mass keeps both near their values at rest; a gas spreads. Then
    whether the point was stationary, and the commit."""
    rows = trace["rows"]
    spread = [r["grain_top"] - r["grain_bottom"] for r in rows]
    com = [r["grain_centre_of_mass"] - r["floor"] for r in rows]
    return [1e3 * statistics.mean(spread), 1e3 * max(spread), 1e3 * statistics.mean(com), 1e3 * max(com),
            trace["converged"], trace["commit"]]


EXPANSION_COLUMNS = ["spread_mean_mm", "spread_max_mm", "com_mean_mm", "com_max_mm", "converged", "commit"]


def figure_claim7(out, traces):
    frequencies = sorted(traces)
    values = [expansion(traces[f]) for f in frequencies]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, name in enumerate(("mean spread, lowest to highest grain centre", "largest spread",
                              "mean height of the centre of mass above the floor",
                              "largest height of the centre of mass")):
        plot_points(ax, frequencies, [v[k] for v in values], [0.0] * len(values), [v[4] for v in values], COLOURS[k],
                    MARKERS[k], name)
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("bed (mm), over 3 recorded cycles")
    ax.set_title("Claim 7: the bed's expansion against frequency, L_z = 0.12255 m")
    save(fig, out / "claim7.png", [ax])
    write_csv(out / "claim7.csv", ["f"] + EXPANSION_COLUMNS, [[f] + v for f, v in zip(frequencies, values)])


def set_label(gamma_n, gamma_t):
    return f"gamma_n = {gamma_n:g}, gamma_t = {gamma_t:g}"


def fig3_groups(points):
    groups = {}
    for p in points:
        groups.setdefault((p["contact.gamma_n"], p["contact.gamma_t"]), []).append(p)
    for group in groups.values():
        group.sort(key=lambda p: p["f"])
    return groups


def model_lines(ax, model_points, field="z_amp", scale=1e3):
    if field == "z_amp":
        ax.plot([p["f"] for p in model_points], [scale * p["z_amp"] for p in model_points], "k-", lw=1.0,
                label="zero-restitution model: the window's half range")
        ax.plot([p["f"] for p in model_points], [scale * p["z_amp_cycle_mean"] for p in model_points], "k:", lw=1.2,
                label="zero-restitution model: mean of each cycle's half range (as the DEM)")
    else:
        ax.plot([p["f"] for p in model_points], [p["E_imp"] for p in model_points], "k-", lw=1.0,
                label="zero-restitution model: impacts")


def figure_3a(out, sweep, model):
    points = sweep_points(sweep)
    groups = fig3_groups(points)
    model_points = load(model)["points"]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    analytic_lines(ax, 0.0045, 2.37, 0.227)
    model_lines(ax, model_points)
    rows = []
    for k, (gn, gt) in enumerate(GAMMA_SETS):
        group = groups[(gn, gt)]
        plot_points(ax, [p["f"] for p in group], [p["z_amp"] for p in group], [error(p, "z_amp") for p in group],
                    [p["converged"] for p in group], COLOURS[k], MARKERS[k], "DEM, " + set_label(gn, gt), scale=1e3)
        rows += [[gn, gt] + point_row(p) for p in group]
    frf_axes(ax)
    ax.set_ylabel(Z_LABEL, fontsize=8)
    ax.set_title("Fig. 3a: L_z = 0.12255 m, N = 250")
    save(fig, out / "fig3a.png", [ax])
    write_csv(out / "fig3a.csv", ["gamma_n", "gamma_t"] + POINT_COLUMNS, rows)
    write_csv(out / "fig3a_model.csv", ["f", "z_amp", "z_amp_cycle_mean", "E_imp", "period", "impacts_floor",
                                        "impacts_ceiling"],
              [[p["f"], p["z_amp"], p["z_amp_cycle_mean"], p["E_imp"], p["period"], p["impacts_floor"],
                p["impacts_ceiling"]] for p in model_points])
    return groups, model_points


def figure_3b(out, groups, model_points):
    """One panel per (gamma_n, gamma_t) set, each with the channels it has:
    without gamma_n no collision dissipates, without gamma_t no friction."""
    sets = GAMMA_SETS[:3]
    fig, axes = plt.subplots(1, len(sets), figsize=(12.0, 3.8), sharey=True)
    for ax, (gn, gt) in zip(axes, sets):
        group = groups[(gn, gt)]
        f = [p["f"] for p in group]
        accepted = [p["converged"] for p in group]
        model_lines(ax, model_points, "E_imp")
        # With one channel, the total is that channel: it is drawn once.
        present = [c for c in CHANNELS[1:] if (c[1] == "E_fric" and gt > 0) or (c[1] == "E_coll" and gn > 0)]
        for label, name, colour, marker, line in (list(CHANNELS[:1]) if len(present) > 1 else []) + present:
            plot_points(ax, f, [p[name] for p in group],
                        [error(p, name) if name == "E_grains" else channel_error(p, name) for p in group], accepted,
                        colour, marker, "DEM: " + label + (", collisional + frictional" if name == "E_grains" else ""),
                        line=line)
        ax.set_xlim(*F_RANGE)
        ax.set_xlabel("drive frequency f (Hz)")
        ax.set_title(set_label(gn, gt), fontsize=9)
    axes[0].set_ylabel(E_LABEL)
    fig.suptitle("Fig. 3b: energy dissipated per cycle, by channel (L_z = 0.12255 m, N = 250)")
    # The first panel has every channel: its legend is the figure's.
    save(fig, out / "fig3b.png", list(axes), beside=axes[-1])
    rows = [[gn, gt] + point_row(p) for gn, gt in sets for p in groups[(gn, gt)]]
    write_csv(out / "fig3b.csv", ["gamma_n", "gamma_t"] + POINT_COLUMNS, rows)


def resonance_panel(key, title, fixed, series, shared_cases):
    """An "at resonance" panel against gamma, with each point's f_r below
    (once where every series is of the same cases)."""
    fig, (ax, below) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    for k, (label, group, value, uncertainty, scale, colour, marker, line) in enumerate(series):
        x = [c[key] for c in group]
        accepted = [c["converged"] for c in group]
        plot_points(ax, x, [value(c) for c in group], [uncertainty(c) for c in group], accepted, colour, marker, label,
                    scale=scale, line=line)
        if k == 0 or not shared_cases:
            plot_points(below, x, [c["f_r"] for c in group], [known(c["f_r_uncertainty"]) / 2 for c in group],
                        accepted, "black" if shared_cases else colour, marker, None)
    ax.set_title(title)
    below.set_ylabel("f_r (Hz), bar: f_r_uncertainty")
    below.set_xlabel(f"{key.split('.')[1]} (kg m^-1/2 s^-1), {fixed}")
    return fig, ax, below


def energy_at_resonance(out, name, resonance, key, title, fixed):
    cases = resonance_cases(resonance)
    cases.sort(key=lambda c: (c[key], c.get("grains.seed", 1)))

    series = [("total (its bar with f_r's uncertainty)", cases, lambda c: c["E_grains_r"],
               lambda c: known(c["E_grains_r_std"]), 1.0) + CHANNELS[0][2:]]
    series += [(label, cases, lambda c, n=name: c[n], lambda c, n=name: channel_error(c, n), 1.0, colour, marker, line)
               for label, name, colour, marker, line in CHANNELS[1:]]
    fig, ax, below = resonance_panel(key, title, fixed, series, True)
    ax.set_ylabel("energy per cycle at resonance (J)")
    save(fig, out / f"{name}.png", [ax, below])
    write_csv(out / f"{name}.csv", [key] + CASE_COLUMNS, [[c[key]] + case_row(c) for c in cases])
    return cases


def figure_4(out, name, resonance, key, title, fixed, grains_250=None):
    """z_r against gamma per N at m_p = 0.227 kg. Where N = 250 is not among the
    counts run, its cases are Fig. 3c's or 3d's (grains_250): the
    same grains, since 250 grains of 0.227 kg are the paper's."""
    cases = resonance_cases(resonance)
    if grains_250 is not None:
        cases = cases + [dict(c, **{"grains.count": 250}) for c in grains_250]

    series = [(f"N = {n}", sorted([c for c in cases if c["grains.count"] == n], key=lambda c: c[key]),
               lambda c: c["z_r"], lambda c: c["z_r_std"], 1e3, COLOURS[k], MARKERS[k], "-")
              for k, n in enumerate(sorted({c["grains.count"] for c in cases}))]
    fig, ax, below = resonance_panel(key, title, fixed, series, False)
    ax.set_ylabel("resonant amplitude z_r (mm)")
    save(fig, out / f"{name}.png", [ax, below])
    rows = [[c["grains.count"], c[key]] + case_row(c) for c in sorted(cases, key=lambda c: (c["grains.count"], c[key]))]
    write_csv(out / f"{name}.csv", ["N", key] + CASE_COLUMNS, rows)


def figure_5c(out, sweeps, traces):
    """Claim 6 at fixed frequencies: the tall box's grain dissipation per
    cycle against gamma_n and gamma_t, and the bed's expansion (traces)."""
    fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.0), sharey=True)
    rows = []
    for ax, (name, key, fixed) in zip(axes, (("fig5c-n", "contact.gamma_n", "gamma_t = 10980"),
                                             ("fig5c-t", "contact.gamma_t", "gamma_n = 3660"))):
        points = sweep_points(sweeps[name])
        for k, (f, group) in enumerate(sorted(by_case(points, "f").items())):
            group.sort(key=lambda p: p[key])
            plot_points(ax, [1e-3 * p[key] for p in group], [p["E_grains"] for p in group],
                        [error(p, "E_grains") for p in group], [p["converged"] for p in group], COLOURS[k], MARKERS[k],
                        f"f = {f} Hz")
            rows += [[key.split(".")[1], p[key]] + point_row(p) for p in group]
        ax.set_xlabel(f"{key.split('.')[1]} (1000 kg m^-1/2 s^-1), {fixed}")
    axes[0].set_ylabel(E_LABEL)
    fig.suptitle("Claim 6 at fixed frequencies: tall enclosure (L_z = 0.282 m), N = 250")
    save(fig, out / "fig5c.png", list(axes), beside=axes[-1])
    write_csv(out / "fig5c.csv", ["varied", "gamma"] + POINT_COLUMNS, rows)
    write_csv(out / "fig5c_expansion.csv", ["gamma_n", "f"] + EXPANSION_COLUMNS,
              [[g, traces[g]["f"]] + expansion(traces[g]) for g in sorted(traces)])


def figure_materials(out, sweep, reference):
    """The optimum's FRF at other Young's moduli and friction coefficients,
    against the reference grains (Fig. 3a's reference set)."""
    points = sweep_points(sweep)
    fig, (ax, right) = plt.subplots(1, 2, figsize=(12.0, 4.2))
    rows = []
    series = [("steel: E = 200 GPa, mu = 0.3 (Fig. 3a)", reference, 1.0, 0.3)]
    for m, u in MATERIALS:
        group = sorted([p for p in points if math.isclose(p["contact.kn"], REFERENCE_KN * m)
                        and math.isclose(p["contact.mu"], u)], key=lambda p: p["f"])
        series.append((f"E x {m:g}, mu = {u:g}", group, m, u))
    frequencies = {p["f"] for p in points}
    for k, (label, group, m, u) in enumerate(series):
        group = [p for p in group if p["f"] in frequencies]
        f = [p["f"] for p in group]
        accepted = [p["converged"] for p in group]
        # The five series side by side at each frequency, 0.04 Hz apart.
        dx = 0.04 * (k - (len(series) - 1) / 2)
        plot_points(ax, f, [p["z_amp"] for p in group], [error(p, "z_amp") for p in group], accepted, COLOURS[k],
                    MARKERS[k], label, scale=1e3, dx=dx)
        plot_points(right, f, [p["E_grains"] for p in group], [error(p, "E_grains") for p in group], accepted,
                    COLOURS[k], MARKERS[k], label, dx=dx)
        rows += [[m, u] + point_row(p) for p in group]
    ax.set_ylabel(Z_LABEL, fontsize=8)
    right.set_ylabel(E_LABEL)
    for a in (ax, right):
        a.set_xlabel("drive frequency f (Hz)")
    fig.suptitle("Material properties at the optimum (L_z = 0.12255 m, N = 250; gamma_n, gamma_t at the reference)")
    save(fig, out / "materials.png", [ax, right], beside=right)
    write_csv(out / "materials.csv", ["young_ratio", "mu"] + POINT_COLUMNS, rows)


def materials_resonance(out, resonance):
    cases = resonance_cases(resonance)
    write_csv(out / "materials_resonance.csv", ["young_ratio", "mu"] + CASE_COLUMNS,
              [[c["contact.kn"] / REFERENCE_KN, c["contact.mu"]] + case_row(c) for c in cases])


def start_cost(out, linear, zero_restitution):
    """Item 2's measurement: Fig. 3a's reference set from each start."""
    rows = []
    for start, path in (("linear", linear), ("zero-restitution", zero_restitution)):
        points = sweep_points(path)
        rows += [[start] + point_row(p) for p in points
                 if (p.get("contact.gamma_n", REFERENCE_GAMMA_N), p.get("contact.gamma_t", REFERENCE_GAMMA_T))
                 == (REFERENCE_GAMMA_N, REFERENCE_GAMMA_T)]
    write_csv(out / "start_cost.csv", ["run_start"] + POINT_COLUMNS, rows)


def main():
    global CONFIG, QUICK_RUN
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
    QUICK_RUN = args.quick
    # Runs start in ROOT: a relative --pdem is the caller's.
    args.pdem = str(Path(args.pdem).resolve())
    CONFIG = QUICK if args.quick else FULL
    out = (args.out or ROOT / "paper" / ("results-quick" if args.quick else "results")).resolve()
    out.mkdir(parents=True, exist_ok=True)
    if not Path(args.pdem).exists():
        sys.exit(f"paper: no pdem at {args.pdem}: build it first (scripts/build)")
    identity = subprocess.run([args.pdem, "model", "sdof", "--f", "1", "--json"], check=True, capture_output=True,
                              text=True)
    runner = Runner(args.pdem, out, args.jobs, json.loads(identity.stdout)["meta"]["commit"])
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
        runs["traces"] = {f: runner.add("trace", [args.pdem, "trace", OPTIMUM, "--f", repr(f), "--cycles", "3", "--json"]
                                        + settings, "trace.json", stdout=True) for f in frequencies}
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
                                                             "--json", "--set", f"contact.gamma_n={g!r}"] + settings,
                                              "trace.json", stdout=True)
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
    runner.run()

    figures = out / "figures"
    figures.mkdir(exist_ok=True)
    if "fig2a" in runs:
        figure_2a(figures, runs["fig2a"])
    if "fig2a-scan" in runs:
        figure_2a_scan(figures, runs["fig2a-scan"], runs["fig2a-scan-model"])
    for panel, f in TRACES:
        if want(f"fig2{panel}"):
            figure_trace(figures, load_trace(runs["traces"][f]), panel, f)
    if want("claim7"):
        figure_claim7(figures, {f: load_trace(folder) for f, folder in runs["traces"].items()})
    if "fig3a" in runs:
        groups, model_points = figure_3a(figures, runs["fig3a"], runs["model"])
        figure_3b(figures, groups, model_points)
    titles = {"fig3c": ("Fig. 3c: at resonance, L_z = 0.12255 m, N = 250", "gamma_t = 10980"),
              "fig3d": ("Fig. 3d: at resonance, L_z = 0.12255 m, N = 250", "gamma_n = 3660"),
              "fig5a": ("Fig. 5a: at resonance, tall enclosure (L_z = 0.282 m)", "gamma_t = 10980"),
              "fig5b": ("Fig. 5b: at resonance, tall enclosure (L_z = 0.282 m)", "gamma_n = 3660")}
    at_resonance = {}
    for name, (title, fixed) in titles.items():
        if name in runs:
            at_resonance[name] = energy_at_resonance(figures, name, runs[name], against[name][1], title, fixed)
    for name, key, fixed, same in (("fig4a", "contact.gamma_n", "gamma_t = 10980", "fig3c"),
                                   ("fig4b", "contact.gamma_t", "gamma_n = 3660", "fig3d")):
        if name in runs:
            figure_4(figures, name, runs[name], key, f"Fig. {name[3:]}: at resonance, m_p = 0.227 kg", fixed,
                     at_resonance.get(same) if 250 not in counts else None)
    if "fig5c-n" in runs:
        figure_5c(figures, runs, {g: load_trace(folder) for g, folder in runs["fig5c-traces"].items()})
    if "claim6-seeds" in runs:
        energy_at_resonance(figures, "claim6_seeds", runs["claim6-seeds"], "contact.gamma_n",
                            "Claim 6: the tall box at two gamma_n, three seeds each", "gamma_t = 10980")
    if "materials" in runs:
        figure_materials(figures, runs["materials"], groups[GAMMA_SETS[0]])
    if "materials-resonance" in runs:
        materials_resonance(figures, runs["materials-resonance"])
    if "start-cost" in runs:
        start_cost(figures, runs["fig3a"], runs["start-cost"])
    print(f"paper: figures and their CSVs in {figures}")
    # paper/REPORT.md is the full run's (of every panel drawn so far, when
    # it is run in parts); any other run's report stays in its folder.
    report = ROOT / "paper" / "REPORT.md" if out == (ROOT / "paper" / "results").resolve() else out / "REPORT.md"
    subprocess.run([sys.executable, str(ROOT / "paper" / "write_report.py"), "--results", str(out), "--report",
                    str(report)] + (["--quick"] if QUICK_RUN else []), check=True)


if __name__ == "__main__":
    main()
