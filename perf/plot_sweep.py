#!/usr/bin/python3
"""Plots a pdem sweep (sweep.json): the frequency response with the analytic
empty-enclosure curves (PHYSICS.md section 6), and the energy dissipated per
cycle by channel. Usage: plot_sweep.py SWEEP.json OUTPUT_PREFIX
Writes OUTPUT_PREFIX-frf.png and OUTPUT_PREFIX-energy.png. Run with Debian's
/usr/bin/python3 (python3-matplotlib)."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def sdof_ratio(mass, spring, dashpot, f):
    w = 2 * math.pi * f
    return math.sqrt((spring**2 + (dashpot * w) ** 2) / ((spring - mass * w * w) ** 2 + (dashpot * w) ** 2))


def group_key(point, grid_keys):
    return tuple((k, point[k]) for k in grid_keys)


def main(path, prefix):
    with open(path) as handle:
        document = json.load(handle)
    meta, points = document["meta"], document["points"]
    enclosure = meta["enclosure"]
    amplitude = meta["amplitude"]
    grains_mass = meta["grains"] * meta["grain_mass"]
    grid_keys = [k for k in points[0] if "." in k] if points else []  # scene keys are section.key
    groups = {}
    for p in points:
        groups.setdefault(group_key(p, grid_keys), []).append(p)

    f_min = min(p["f"] for p in points)
    f_max = max(p["f"] for p in points)
    fine = [f_min + (f_max - f_min) * k / 2000 for k in range(2001)]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(fine, [amplitude * sdof_ratio(enclosure["mass"], enclosure["spring"], enclosure["dashpot"], f) for f in fine],
            "k-", lw=1, label="empty enclosure (analytic)")
    ax.plot(fine, [amplitude * sdof_ratio(enclosure["mass"] + grains_mass, enclosure["spring"], enclosure["dashpot"], f)
                   for f in fine], "--", color="tab:brown", lw=1, label="mass M + m_p (analytic)")
    for key, group in groups.items():
        group.sort(key=lambda p: p["f"])
        label = "DEM" + ("".join(f", {k}={v}" for k, v in key) if key else "")
        ax.errorbar([p["f"] for p in group], [p["z_amp"] for p in group], yerr=[p["z_amp_std"] for p in group],
                    fmt="o-", ms=4, capsize=2, label=label)
    ax.set_yscale("log")
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("enclosure amplitude z_max (m)")
    ax.set_title(f"Frequency response, N = {meta['grains']}, L_z = {enclosure['height']} m")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(prefix + "-frf.png", dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    markers = iter("os^vD<>ph*")
    for key, group in groups.items():
        group.sort(key=lambda p: p["f"])
        suffix = "".join(f", {k}={v}" for k, v in key)
        marker = next(markers, "o")
        f = [p["f"] for p in group]
        ax.plot(f, [p["E_coll"] + p["E_fric"] for p in group], marker + "-", color="black", ms=4, label="grains, total" + suffix)
        ax.plot(f, [p["E_coll"] for p in group], marker + "--", color="tab:red", ms=4, label="collisional" + suffix)
        ax.plot(f, [p["E_fric"] for p in group], marker + ":", color="tab:blue", ms=4, label="frictional" + suffix)
        ax.plot(f, [p["E_dashpot"] for p in group], marker + "-.", color="tab:gray", ms=3, label="dashpot" + suffix)
    ax.set_xlabel("drive frequency f (Hz)")
    ax.set_ylabel("energy dissipated per cycle (J)")
    ax.set_title("Energy dissipated per cycle by channel")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(prefix + "-energy.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
