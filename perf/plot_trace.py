#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plots a pdem trace (trace.csv) in the style of the paper's Fig. 2b-d: floor
and ceiling of the enclosure, the band between the lowermost and uppermost
grain centres, and the grains' centre of mass. Usage: plot_trace.py TRACE.csv
OUTPUT_PREFIX; writes OUTPUT_PREFIX.png. Run with /usr/bin/python3."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pdem_csv import read_rows  # noqa: E402
from plot_output import save_figure  # noqa: E402


def main(path, prefix):
    rows = [{k: float(v) for k, v in row.items()} for row in read_rows(path)]
    t = [r["t"] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(t, [r["floor"] for r in rows], "k-", lw=1.5, label="floor / ceiling")
    ax.plot(t, [r["ceiling"] for r in rows], "k-", lw=1.5)
    ax.fill_between(t, [r["grain_bottom"] for r in rows], [r["grain_top"] for r in rows], color="tab:orange",
                    alpha=0.5, label="grains (lowermost to uppermost centre)")
    ax.plot(t, [r["grain_centre_of_mass"] for r in rows], "r:", lw=1.5, label="grains' centre of mass")
    ax.plot(t, [r["base"] for r in rows], "-", color="tab:gray", lw=0.8, label="base")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("height z (m)")
    ax.legend(fontsize=8, loc="center right")
    fig.tight_layout()
    save_figure(fig, prefix + ".png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
