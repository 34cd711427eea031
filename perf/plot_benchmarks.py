#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plots the dense-bed benchmark (bench_bed JSON): median time per
particle-step against N, one line per kernel. Usage: plot_benchmarks.py
BENCH_BED.json OUTPUT.png (Debian's /usr/bin/python3 with matplotlib)."""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"1": "scalar", "2": "avx2", "3": "avx512"}


def main(path, output):
    with open(path) as handle:
        document = json.load(handle)
    lines = {}
    for b in document["benchmarks"]:
        if b.get("aggregate_name") != "median" or not b["name"].startswith("bed_step/"):
            continue
        fields = dict(re.findall(r"(\w+):(\d+)", b["name"]))
        if fields["threads"] != "1":
            continue
        lines.setdefault(NAMES[fields["isa"]], []).append((int(fields["N"]), b["time_per_particle_step"] * 1e9))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for name, points in sorted(lines.items()):
        points.sort()
        ax.plot([n for n, _ in points], [t for _, t in points], "o-", label=name)
    ax.set_xscale("log")
    ax.set_xlabel("grains N")
    ax.set_ylabel("time per particle-step (ns), median")
    ax.set_title("Dense bed, one thread\n" + document["context"].get("machine", ""), fontsize=8)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(output, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
