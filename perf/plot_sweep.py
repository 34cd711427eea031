#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plots a pdem sweep (sweep.json): the frequency response with the analytic
empty-enclosure and M + m_p curves (docs/paper.md, The reference models) and, where pdem's
path is given, the zero-restitution model of each case; and the energy
dissipated per cycle by channel, one panel per case, with the model's impact
losses. Usage: plot_sweep.py SWEEP.json OUTPUT_PREFIX [PDEM]
Writes OUTPUT_PREFIX-frf.png and OUTPUT_PREFIX-energy.png (and
OUTPUT_PREFIX-model.json, the model curves). Run with Debian's
/usr/bin/python3 (python3-matplotlib)."""
import json
import math
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_output import save_figure, save_json  # noqa: E402


def sdof_ratio(mass, spring, dashpot, f):
    w = 2 * math.pi * f
    return math.sqrt((spring**2 + (dashpot * w) ** 2) / ((spring - mass * w * w) ** 2 + (dashpot * w) ** 2))


def case_label(keys):
    """The case's keys, or "the scene" for a sweep without --grid or --zip."""
    return ", ".join(f"{k.split('.')[1]} = {v}" for k, v in keys) if keys else "the scene"


def model_curve(pdem, meta, keys, points, f_min, f_max):
    """The zero-restitution model of one case, with the clearance above its settled bed."""
    height = dict(keys).get("enclosure.height", meta["enclosure"]["height"])
    clearance = height - points[0]["bed_surface"]
    command = [pdem, "model", "zero-restitution"]
    if meta["scene"].endswith(".toml"):
        command += ["--scene", meta["scene"]]
    for assignment in meta["overrides"] + [f"{k}={v}" for k, v in keys]:
        command += ["--set", assignment]
    step = max((f_max - f_min) / 120, 1e-3)
    command += ["--clearance", repr(clearance), "--f", f"{f_min}:{f_max}:{step}", "--cycles", "300", "--json"]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        print(f"plot_sweep: no model curve for {case_label(keys)}: {result.stderr.strip()}", file=sys.stderr)
        return None
    return {"keys": keys, "clearance": clearance, "points": json.loads(result.stdout)["points"]}


def main(path, prefix, pdem=None):
    with open(path) as handle:
        document = json.load(handle)
    meta = document["meta"]
    points = [p for p in document["points"] if p.get("error") is None]  # a failed point has no result to plot
    enclosure = meta["enclosure"]
    amplitude = meta["amplitude"]
    grains_mass = meta["grains"] * meta["grain_mass"]
    grid_keys = [k for k in points[0] if "." in k] if points else []  # scene keys are section.key
    cases = {}
    for p in points:
        cases.setdefault(tuple((k, p[k]) for k in grid_keys), []).append(p)
    for group in cases.values():
        group.sort(key=lambda p: p["f"])
    f_min = min(p["f"] for p in points)
    f_max = max(p["f"] for p in points)
    with_model = pdem is not None and meta["drive_mode"] == "spring" and any(p["bed_surface"] > 0 for p in points)
    models = {}
    if with_model:
        for keys, group in cases.items():
            models[keys] = model_curve(pdem, meta, list(keys), group, f_min, f_max)
        save_json([m for m in models.values() if m], prefix + "-model.json")

    fine = [f_min + (f_max - f_min) * k / 1000 for k in range(1001)]
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    ax.plot(fine, [amplitude * sdof_ratio(enclosure["mass"], enclosure["spring"], enclosure["dashpot"], f) for f in fine],
            "--", color="tab:orange", lw=1, label="empty enclosure (analytic)")
    if grains_mass > 0:
        ax.plot(fine, [amplitude * sdof_ratio(enclosure["mass"] + grains_mass, enclosure["spring"],
                                              enclosure["dashpot"], f) for f in fine],
                "--", color="tab:brown", lw=1, label="M + m_p (analytic)")
    # Case colours, leaving orange and brown to the analytic curves.
    palette = ["tab:blue", "tab:green", "tab:red", "tab:purple", "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
    for n, (keys, group) in enumerate(cases.items()):
        colour = palette[n % len(palette)]
        ax.errorbar([p["f"] for p in group], [p["z_amp"] for p in group], yerr=[p["z_amp_std"] for p in group],
                    fmt="o", color=colour, ms=4, capsize=2, label=f"DEM, {case_label(keys)}" if keys else "DEM")
        model = models.get(keys)
        if model:
            ax.plot([q["f"] for q in model["points"]], [q["z_amp"] for q in model["points"]], "-", color=colour, lw=1,
                    label=f"zero-restitution model, G = {model['clearance'] * 1e3:.1f} mm")
    ax.set_yscale("log")
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("enclosure amplitude z_max (m)")
    ax.set_title(f"Frequency response, N = {meta['grains']}, L_z = {enclosure['height']} m")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    ax.grid(True, which="both", alpha=0.3)
    save_figure(fig, prefix + "-frf.png", dpi=120, bbox_inches="tight")
    plt.close(fig)

    columns = min(3, len(cases))
    rows = math.ceil(len(cases) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.2 * rows), sharex=True, sharey=True,
                             squeeze=False)
    for ax in axes.flat[len(cases):]:
        ax.set_visible(False)
    for ax, (keys, group) in zip(axes.flat, cases.items()):
        f = [p["f"] for p in group]
        ax.plot(f, [p["E_coll"] + p["E_fric"] for p in group], "o-", color="black", ms=4, label="grains, total")
        ax.plot(f, [p["E_coll"] for p in group], "^--", color="tab:red", ms=4, label="collisional")
        ax.plot(f, [p["E_fric"] for p in group], "s:", color="tab:blue", ms=4, label="frictional")
        ax.plot(f, [p["E_dashpot"] for p in group], "-.", color="tab:gray", lw=1, label="dashpot")
        model = models.get(keys)
        if model:
            ax.plot([q["f"] for q in model["points"]], [q["E_imp"] for q in model["points"]], "-", color="tab:green",
                    lw=1, label="zero-restitution model, impacts")
        ax.set_title(case_label(keys), fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("drive frequency f (Hz)")
    for ax in axes[:, 0]:
        ax.set_ylabel("energy per cycle (J)")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 0.95))
    fig.suptitle("Energy dissipated per cycle by channel")
    fig.tight_layout()
    save_figure(fig, prefix + "-energy.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
