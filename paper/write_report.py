#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""paper/REPORT.md from the CSVs that paper/make_figures.py writes: every
number in the report is computed here from them, and every verdict follows
a rule stated next to it, so the report cannot drift from its data nor say
more than it holds.

Usage: write_report.py [--results DIR] [--report FILE]
(default: paper/results and paper/REPORT.md). A panel whose CSV is missing
is reported as not computed yet."""
import argparse
import csv
import math
import statistics
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OPTIMUM_HEIGHT = 0.12255
REFERENCE = (3660.0, 10980.0)  # Fig. 3a's reference (gamma_n, gamma_t)
# Two values differ where they are more than SIGNIFICANT combined standard
# errors apart (a report compares many pairs, and 2 would flag one pair in
# twenty by chance) and more than the tolerance the points were run to.
SIGNIFICANT = 3.0
# A verdict says "confirmed" only where the values it compares are known to
# RESOLVED (two standard errors); else it says "consistent, not resolved".
RESOLVED = 0.10
TOLERANCE = 0.01  # main reads it from the CSVs: the largest `tolerance` of any point
# The CSVs of a whole run (paper/make_figures.py).
PANEL_CSVS = ["fig2a", "fig2a_scan", "claim7", "fig3a", "fig3b", "fig3c", "fig3d", "fig4a", "fig4b", "fig5a", "fig5b",
              "fig5c", "claim6_seeds", "materials", "materials_resonance", "start_cost"]


def number(text):
    if text in ("True", "False"):
        return text == "True"
    if text == "":
        return float("nan")
    try:
        return float(text)
    except ValueError:
        return text


def read(folder, name):
    path = folder / f"{name}.csv"
    if not path.exists():
        return None
    with open(path) as handle:
        return [{k: number(v) for k, v in row.items()} for row in csv.DictReader(handle)]


def finite(x):
    return isinstance(x, float) and math.isfinite(x)


def mm(value):
    return f"{1e3 * value:.2f}"


def pm(value, error, scale=1.0, digits=2):
    """value +- two standard errors."""
    return f"{scale * value:.{digits}f} ± {2 * scale * error:.{digits}f}"


def combined(a, b):
    return math.hypot(a, b)


def differs(a, a_error, b, b_error):
    """Whether two values differ, significantly and by more than TOLERANCE."""
    return abs(a - b) > SIGNIFICANT * combined(a_error, b_error) and abs(a - b) > TOLERANCE * 0.5 * abs(a + b)


def resolved(value, error):
    return finite(error) and 2 * error <= RESOLVED * abs(value)


def verdict(holds, all_resolved, what=""):
    if not holds:
        return "not confirmed" + what
    return "confirmed" + what if all_resolved else "consistent, not resolved" + what


def weights(e):
    return [1.0 / v**2 if finite(v) and v > 0 else 0.0 for v in e]


def weighted_trend(x, y, e):
    """Weighted least-squares slope of y against x, its standard error, the
    line's chi^2 per degree of freedom, and whether the values fall (-1) or
    rise (1) at every step in the order of x; the errors are scaled up by
    sqrt(chi^2 / dof) where the line does not fit within them, so the
    trend's uncertainty includes the scatter.
    None with fewer than three values of known error: no trend can be told
    from scatter."""
    w = weights(e)
    used = [(wi, xi, yi) for wi, xi, yi in zip(w, x, y) if wi > 0]
    if len({xi for _, xi, _ in used}) < 3:
        return None
    sw = sum(wi for wi, _, _ in used)
    mx = sum(wi * xi for wi, xi, _ in used) / sw
    my = sum(wi * yi for wi, _, yi in used) / sw
    sxx = sum(wi * (xi - mx) ** 2 for wi, xi, _ in used)
    slope = sum(wi * (xi - mx) * (yi - my) for wi, xi, yi in used) / sxx
    chi2 = sum(wi * (yi - my - slope * (xi - mx)) ** 2 for wi, xi, yi in used) / max(1, len(used) - 2)
    steps = [b - a for (_, _, a), (_, _, b) in zip(sorted(used, key=lambda u: u[1]), sorted(used, key=lambda u: u[1])[1:])]
    monotonic = -1 if all(d < 0 for d in steps) else 1 if all(d > 0 for d in steps) else 0
    return slope, math.sqrt(1.0 / sxx) * max(1.0, math.sqrt(chi2)), chi2, monotonic


# A line that misses its points by more than this (chi^2 per degree of
# freedom) does not describe them: no "falls" or "rises" is read from it.
LINE_FITS = 3.0


def trend_words(trend):
    if trend is None:
        return "has too few values for a trend"
    slope, slope_error, chi2, monotonic = trend
    if chi2 > LINE_FITS:
        # Not a line: read the values' order instead.
        shape = {-1: "falls", 1: "rises", 0: "varies, neither falling nor rising throughout"}[monotonic]
        return f"{shape}, not along a line (chi^2 per degree of freedom {chi2:.0f})"
    if slope < -2 * slope_error:
        return "falls"
    if slope > 2 * slope_error:
        return "rises"
    return "shows no trend beyond two standard errors"


def weighted_mean(y, e):
    w = weights(e)
    return sum(wi * yi for wi, yi in zip(w, y)) / sum(w) if sum(w) > 0 else statistics.mean(y)


def spread(values):
    mean = statistics.mean(values)
    return (max(values) - min(values)) / mean if mean else 0.0


def not_yet(panels):
    return [f"Not computed yet: {panels} (their CSVs are not in this run's results).", ""]


def flagged(rows):
    return [r for r in rows if not r["converged"]]


def state(row):
    return row["stationarity"] if "stationarity" in row else ("stationary" if row["converged"] else "flagged")


def the_run(folder, quick):
    lines = ["## The run behind it", ""]
    parts = read(folder.parent, "parts") or []
    commits = set()
    for path in sorted(folder.glob("*.csv")):
        with open(path) as handle:
            for row in csv.DictReader(handle):
                if row.get("commit"):
                    commits.add(row["commit"])
    kind = "quick run (`scripts/paper --quick`)" if quick else \
        "full run (`scripts/paper`: pdem's default stationarity settings, f_r to 0.05 Hz)"
    where = folder.relative_to(ROOT) if folder.is_relative_to(ROOT) else folder
    lines += [f"A {kind}, its points run to a tolerance of {100 * TOLERANCE:g} % (the largest `tolerance` in its CSVs);",
              f"the figures and the CSVs every number here comes from are in `{where}`.", ""]
    if quick:
        lines += ["A quick run checks that every panel can be made: its verdicts rest on a few points a panel and",
                  "stand for nothing more; the full run's report is `paper/REPORT.md`.", ""]
    present = [name for name in PANEL_CSVS if (folder / f"{name}.csv").exists()]
    lines += [f"Panels computed so far: {len(present)} of {len(PANEL_CSVS)}"
              + (f" ({', '.join(present)})" if present else "") + "; the rest are reported as not computed yet.", ""]
    if commits:
        lines += [f"pdem commit of every point: {', '.join(sorted(commits))}"
                  + (" (more than one: the parts were not run from one commit)" if len(commits) > 1 else "") + ".", ""]
    if parts:
        total = sum(p["wall_s"] for p in parts)
        cpus = sorted({f"{p['cpu']} ({int(p['host_cores'])} cores, {int(p['jobs'])} jobs)" for p in parts})
        lines += [f"Computation so far: {len(parts)} part(s), {total / 3600:.2f} h of wall time in all, on "
                  f"{'; '.join(cpus)} (`parts.csv`).", ""]
    lines += ["Conventions:", "",
              "- z_amp is the mean over the measured cycles of each cycle's half range of the enclosure's motion;",
              "  \"energy\" is what the grains dissipate per cycle, collisional plus frictional.",
              "- Every ± of a value is two standard errors: the correlation-corrected standard error of the point's",
              "  mean and the transient it reports left, in quadrature (docs/stationarity.md). The total energy at",
              "  resonance also holds what f_r's uncertainty moves it by; z_r and the channels at f_r do not.",
              "- f_r ± is `f_r_uncertainty` itself: the search's final bracket half-width, or the fitted vertex's",
              "  standard error where the search stopped on the scatter (docs/paper.md).",
              f"- Two values differ where they are more than {SIGNIFICANT:g} combined standard errors and more than the",
              f"  tolerance ({100 * TOLERANCE:g} %) apart. A verdict says \"confirmed\" only where every value it compares",
              f"  is known to {100 * RESOLVED:g} % (two standard errors) and none is flagged; otherwise \"consistent, not",
              "  resolved\" where nothing differs.",
              "- Flagged points did not pass the stationarity test within run.max_cycles; they are listed and left",
              "  out of every comparison.", ""]
    return lines


def claim1(folder):
    lines = ["## Claim 1: there is an optimum height", "",
             "> There is an optimum enclosure height (0.12255 m for N = 250) at which the resonant amplitude is",
             "> smallest (Fig. 2a).", ""]
    scan, model = read(folder, "fig2a_scan"), read(folder, "fig2a_scan_model")
    if scan is None:
        return lines + not_yet("Fig. 2a's scan")
    lines += ["| L_z (m) | f_r (Hz) | z_r (mm) | stationarity |", "|---|---|---|---|"]
    lines += [f"| {c['L_z']:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | {pm(c['z_r'], c['z_r_std'], 1e3)} | "
              f"{state(c)} |" for c in scan]
    accepted = [c for c in scan if c["converged"]]
    if len(accepted) < 2:
        return lines + ["", "**Verdict: not decided:** fewer than two accepted heights.", ""]
    best = min(accepted, key=lambda c: c["z_r"])
    others = [c for c in accepted if c is not best]
    higher = all(differs(c["z_r"], c["z_r_std"], best["z_r"], best["z_r_std"]) for c in others)
    below = [c["L_z"] for c in scan if c["L_z"] < best["L_z"]]
    above = [c["L_z"] for c in scan if c["L_z"] > best["L_z"]]
    lines += ["", f"Smallest accepted z_r: {pm(best['z_r'], best['z_r_std'], 1e3)} mm at L_z = {best['L_z']:g} m."]
    if flagged(scan):
        lines.append("Flagged, left out: " + ", ".join(f"L_z = {c['L_z']:g} m" for c in flagged(scan)) + ".")
    if model:
        m = min(model, key=lambda c: c["z_r"])
        c = min(model, key=lambda c: c["z_amp_cycle_mean"])
        lines.append(f"The zero-restitution model ({len(model)} heights) has its smallest z_r (the window's half range "
                     f"at its peak), {mm(m['z_r'])} mm, at L_z = {m['L_z']:g} m (clearance {mm(m['clearance'])} mm); "
                     f"the smallest mean of each cycle's half range at that peak, {mm(c['z_amp_cycle_mean'])} mm, at "
                     f"L_z = {c['L_z']:g} m.")
    bracket = (f"between {max(below):g} and {min(above):g} m, the neighbouring heights scanned" if below and above
               else "at the edge of the heights scanned")
    holds = best["L_z"] == OPTIMUM_HEIGHT and higher
    lines += ["", f"**Verdict: {verdict(holds, resolved(best['z_r'], best['z_r_std']) and not flagged(scan))}.** "
              "Rule: confirmed if the smallest z_r is at 0.12255 m and every other height's differs from it. The "
              f"minimum lies {bracket}: the scan says no more about where exactly it is.", ""]
    return lines


def by_set(rows):
    sets = {}
    for r in rows:
        sets.setdefault((r["gamma_n"], r["gamma_t"]), {})[r["f"]] = r
    return sets


def claim2(folder):
    lines = ["## Claim 2: at the optimum the FRF does not depend on gamma", "",
             "> At the optimum height, N = 250, the FRF is the same for a wide range of gamma_n and gamma_t,",
             "> including gamma_n = 0 and gamma_t = 0; with gamma_n = gamma_t = 0 there is no attenuation, only the",
             "> shift to the M + m_p resonance (Fig. 3a).", ""]
    rows = read(folder, "fig3a")
    if rows is None:
        return lines + not_yet("Fig. 3a")
    sets = by_set(rows)
    damped = [s for s in sets if s != (0.0, 0.0)]
    frequencies = sorted({f for s in damped for f in sets[s]})
    lines += [f"Per frequency, over the {len(damped)} damped sets " + ", ".join(f"({gn:g}, {gt:g})" for gn, gt in damped)
              + ": the spread (max - min) / mean of the accepted points' z_amp, and the largest difference between",
              "two of them in combined standard errors.", "",
              "| f (Hz) | z_amp, mean (mm) | spread | largest difference (s.e.) | flagged |", "|---|---|---|---|---|"]
    differing, all_resolved, largest = [], True, 0.0
    for f in frequencies:
        points = [sets[s][f] for s in damped if f in sets[s]]
        used = [p for p in points if p["converged"]]
        pairs = [(a, b) for i, a in enumerate(used) for b in used[i + 1:]]
        if not pairs:
            lines.append(f"| {f:g} | - | - | - | {len(flagged(points))} |")
            all_resolved = False
            continue
        z = [p["z_amp"] for p in used]
        worst = max(abs(a["z_amp"] - b["z_amp"]) / combined(a["z_amp_error"], b["z_amp_error"]) for a, b in pairs)
        largest = max(largest, spread(z))
        all_resolved = all_resolved and all(resolved(p["z_amp"], p["z_amp_error"]) for p in used) \
            and len(used) == len(damped)
        if any(differs(a["z_amp"], a["z_amp_error"], b["z_amp"], b["z_amp_error"]) for a, b in pairs):
            differing.append((f, spread(z)))
        lines.append(f"| {f:g} | {mm(statistics.mean(z))} | {100 * spread(z):.1f} % | {worst:.1f} | "
                     f"{len(flagged(points))} |")
    lines.append("")
    elastic = sets.get((0.0, 0.0))
    if elastic:
        peak = max(elastic.values(), key=lambda r: r["z_amp"])
        lines += [f"The elastic bed (gamma_n = gamma_t = 0): {len(flagged(list(elastic.values())))} of {len(elastic)} "
                  f"points flagged; its largest z_amp is {mm(peak['z_amp'])} mm at {peak['f']:g} Hz. Flagged points",
                  "are not stationary, so the claim's second half (no attenuation, only the M + m_p shift) is not",
                  "tested here beyond what Fig. 3a shows of them.", ""]
    lines += [f"**Verdict: {verdict(not differing, all_resolved, ' for the damped sets')}.** Rule: confirmed if no "
              "two damped sets differ at any frequency. Largest spread: "
              f"{100 * largest:.1f} %; frequencies where two sets differ: "
              + (", ".join(f"{f:g} Hz ({100 * s:.1f} %)" for f, s in differing) or "none") + ".", ""]
    return lines


def panel_pair(folder, against_gamma_n, against_gamma_t):
    """A pair of panels against gamma_n and gamma_t: (name, key, rows or
    None) each, and the names of those not computed yet."""
    panels = [(against_gamma_n, "contact.gamma_n", read(folder, against_gamma_n)),
              (against_gamma_t, "contact.gamma_t", read(folder, against_gamma_t))]
    return panels, [name for name, _, rows in panels if rows is None]


def at_resonance_table(cases, key, label):
    lines = [f"| {label} | f_r (Hz) | z_r (mm) | E_coll (J) | E_fric (J) | total (J) | stationarity |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| {c[key]:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | {pm(c['z_r'], c['z_r_std'], 1e3)} | "
              f"{pm(c['E_coll'], c['E_coll_error'], digits=3)} | {pm(c['E_fric'], c['E_fric_error'], digits=3)} | "
              f"{pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} | {state(c)} |" for c in cases]
    return lines


def claim3(folder):
    lines = ["## Claim 3: the energy per cycle does not depend on gamma, while its split does", "",
             "> The total energy dissipated per cycle is independent of gamma_n and gamma_t even though its split",
             "> between the collisional and frictional modes changes (Fig. 3b-d).", ""]
    panels, missing = panel_pair(folder, "fig3c", "fig3d")
    if len(missing) == 2:
        return lines + not_yet("Figs. 3c and 3d")
    holds, all_resolved = True, True
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name} (N = 250, L_z = 0.12255 m), at each case's f_r:", ""]
        lines += at_resonance_table(cases, key, key.split(".")[1]) + [""]
        used = [c for c in cases if c["converged"]]
        if len(used) < 2:
            lines += ["Fewer than two accepted cases.", ""]
            holds = False
            continue
        e = [c["E_grains_r"] for c in used]
        mean = weighted_mean(e, [c["E_grains_r_std"] for c in used])
        off = [c for c in used if differs(c["E_grains_r"], c["E_grains_r_std"], mean, 0.0)]
        low, high = min(used, key=lambda c: c["E_coll"]), max(used, key=lambda c: c["E_coll"])
        split_changes = differs(low["E_coll"], low["E_coll_error"], high["E_coll"], high["E_coll_error"])
        share = [c["E_coll"] / c["E_grains_r"] for c in used if c["E_grains_r"] > 0]
        lines += [f"Total: weighted mean {mean:.3f} J, spread {100 * spread(e):.1f} %; {len(off)} of {len(used)} accepted "
                  f"cases differ from the mean. The collisional share runs from {100 * min(share):.0f} to "
                  f"{100 * max(share):.0f} % (the split {'changes' if split_changes else 'does not change'})."
                  + (f" Flagged, left out: {len(flagged(cases))}." if flagged(cases) else ""), ""]
        holds = holds and not off and split_changes
        all_resolved = all_resolved and not flagged(cases) and all(resolved(c["E_grains_r"], c["E_grains_r_std"])
                                                                  for c in used)
    if missing:
        lines += [f"**Verdict: not decided:** {', '.join(missing)} not computed yet.", ""]
    else:
        lines += [f"**Verdict: {verdict(holds, all_resolved)}.** Rule: confirmed if, in each panel, no accepted "
                  "case's total differs from the panel's weighted mean while the collisional energy differs between "
                  "two of its cases.", ""]
    return lines


def claim4(folder):
    lines = ["## Claim 4: the zero-restitution model reproduces the DEM", "",
             "> The zero-restitution single-particle model reproduces the DEM FRF and energy per cycle (Fig. 3a, 3b).",
             ""]
    rows, model = read(folder, "fig3a"), read(folder, "fig3a_model")
    if rows is None or model is None:
        return lines + not_yet("Fig. 3a and the model")
    reference = [r for _, r in sorted(by_set(rows).get(REFERENCE, {}).items()) if r["converged"]]
    if not reference:
        return lines + ["No accepted point of the reference set.", ""]
    f_model = sorted(p["f"] for p in model)
    step = statistics.median(b - a for a, b in zip(f_model, f_model[1:])) if len(f_model) > 1 else float("nan")
    largest_energy = max(r["E_grains"] for r in reference)
    lines += [f"The reference set (3660, 10980), its accepted points, against the model at the nearest of its "
              f"frequencies ({step:.3g} Hz apart):", "",
              "| f (Hz) | DEM z_amp (mm) | model cycle mean / DEM | DEM energy (J) | model E_imp / DEM | model period |",
              "|---|---|---|---|---|---|"]
    z_ratios, e_ratios = [], []
    for r in reference:
        m = min(model, key=lambda p: abs(p["f"] - r["f"]))
        z_ratio = m["z_amp_cycle_mean"] / r["z_amp"]
        e_ratio = m["E_imp"] / r["E_grains"] if r["E_grains"] > 0 else float("nan")
        z_ratios.append((r["f"], z_ratio))
        # The energy where the grains dissipate at least a tenth of their
        # largest: on the flanks both are near zero and their ratio is noise.
        if r["E_grains"] >= 0.1 * largest_energy:
            e_ratios.append((r["f"], e_ratio))
        lines.append(f"| {r['f']:g} | {pm(r['z_amp'], r['z_amp_error'], 1e3)} | {z_ratio:.3f} | "
                     f"{pm(r['E_grains'], r['E_grains_error'], digits=3)} | {e_ratio:.3f} | {int(m['period'])} |")
    z_within = [f for f, q in z_ratios if abs(q - 1) <= 0.05]
    e_within = [f for f, q in e_ratios if abs(q - 1) <= 0.10]
    worst = max(z_ratios, key=lambda t: abs(t[1] - 1))
    worst_e = max(e_ratios, key=lambda t: abs(t[1] - 1)) if e_ratios else (float("nan"), float("nan"))
    holds_z, holds_e = len(z_within) == len(z_ratios), len(e_within) == len(e_ratios)
    words = "confirmed" if holds_z and holds_e else "confirmed for z_amp, not for the energy" if holds_z else \
        "confirmed for the energy, not for z_amp" if holds_e else "not confirmed"
    lines += ["", f"z_amp within 5 % at {len(z_within)} of {len(z_ratios)} frequencies (worst {worst[1]:.3f} at "
              f"{worst[0]:g} Hz); the energy within 10 % at {len(e_within)} of the {len(e_ratios)} frequencies where "
              f"the grains dissipate at least a tenth of their largest (worst {worst_e[1]:.3f} at {worst_e[0]:g} Hz).",
              "", f"**Verdict: {words}.** Rule: the model's cycle-mean amplitude within 5 % of the DEM's at every "
              "frequency, its impact loss within 10 % of the grains' dissipation where that is at least a tenth of "
              "its largest (the model is another system, a point mass: these are closeness criteria, not "
              "measurement errors).", ""]
    return lines


def claim5(folder):
    lines = ["## Claim 5: at constant m_p, N > 100 is universal and small N is not", "",
             "> At constant m_p = 0.227 kg, for N > 100 the resonant amplitude does not depend on gamma_n or",
             "> gamma_t; for small N it falls as either grows (Fig. 4).", ""]
    panels, missing = panel_pair(folder, "fig4a", "fig4b")
    if len(missing) == 2:
        return lines + not_yet("Figs. 4a and 4b")
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name}: z_r (mm) of the accepted cases against {key.split('.')[1]}, and its weighted trend:", "",
                  "| N | z_r: smallest to largest gamma | spread | trend (mm per 1000) | reading | flagged |",
                  "|---|---|---|---|---|---|"]
        for count in sorted({c["N"] for c in cases}):
            group = sorted([c for c in cases if c["N"] == count], key=lambda c: c[key])
            used = [c for c in group if c["converged"]]
            if not used:
                lines.append(f"| {int(count)} | - | - | - | no accepted case | {len(group)} |")
                continue
            trend = weighted_trend([c[key] for c in used], [c["z_r"] for c in used], [c["z_r_std"] for c in used])
            lines.append(f"| {int(count)} | " + ", ".join(mm(c["z_r"]) for c in used)
                         + f" | {100 * spread([c['z_r'] for c in used]):.1f} % | "
                         + (pm(1e6 * trend[0], 1e6 * trend[1]) if trend else "-")
                         + f" | {trend_words(trend)} | {len(flagged(group))} |")
        lines.append("")
    lines += ["**Verdict:** read per N above; no overall verdict is drawn. Rule: a trend is called falling or rising "
              "where the weighted slope is beyond two of its standard errors (scaled by the scatter about the line).",
              ""]
    return lines


def claim6(folder):
    lines = ["## Claim 6: in a tall box the energy depends on gamma and falls as it grows", "",
             "> In a tall enclosure (L_z = 0.282 m, N = 250) the bed is gas-like and the dissipated energy depends",
             "> on gamma_n and gamma_t, decreasing as they grow (Fig. 5).", ""]
    panels, missing = panel_pair(folder, "fig5a", "fig5b")
    readings = []
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name}, at each case's f_r:", ""] + at_resonance_table(cases, key, key.split(".")[1]) + [""]
        damped = [c for c in cases if c[key] > 0 and c["converged"]]
        trend = weighted_trend([c[key] for c in damped], [c["E_grains_r"] for c in damped],
                               [c["E_grains_r_std"] for c in damped])
        words = trend_words(trend)
        readings.append(words)
        slope = f" (weighted slope {pm(1e3 * trend[0], 1e3 * trend[1], digits=3)} J per 1000)" if trend else ""
        lines += [f"Over the accepted cases with {key.split('.')[1]} > 0, the total at resonance {words}{slope}."
                  + (f" Flagged, left out: {len(flagged(cases))}." if flagged(cases) else ""), ""]
    seeds = read(folder, "claim6_seeds")
    if seeds:
        lines += ["Three seeds at two gamma_n (claim6_seeds.csv):", "",
                  "| gamma_n | f_r (Hz) | z_r (mm) | total at f_r (J) | stationarity |", "|---|---|---|---|---|"]
        lines += [f"| {c['contact.gamma_n']:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | "
                  f"{pm(c['z_r'], c['z_r_std'], 1e3)} | {pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} | "
                  f"{state(c)} |" for c in seeds]
        lines.append("")
    fixed = read(folder, "fig5c")
    if fixed:
        lines += ["At fixed frequencies (fig5c.csv): the total (J) of the accepted points against each gamma (> 0),", "",
                  "| varied | f (Hz) | values, smallest to largest gamma | reading | flagged |", "|---|---|---|---|---|"]
        for varied in ("gamma_n", "gamma_t"):
            for f in sorted({r["f"] for r in fixed}):
                group = sorted([r for r in fixed if r["varied"] == varied and r["f"] == f and r["gamma"] > 0],
                               key=lambda r: r["gamma"])
                used = [r for r in group if r["converged"]]
                trend = weighted_trend([r["gamma"] for r in used], [r["E_grains"] for r in used],
                                       [r["E_grains_error"] for r in used])
                lines.append(f"| {varied} | {f:g} | " + (", ".join(f"{r['E_grains']:.3f}" for r in used) or "-")
                             + f" | {trend_words(trend)} | {len(flagged(group))} |")
        lines.append("")
    expansion = read(folder, "fig5c_expansion")
    if expansion:
        lines += ["The bed there (fig5c_expansion.csv, mm, over the recorded cycles): mean and largest spread from the",
                  "lowest to the highest grain centre, mean and largest height of the centre of mass above the floor.",
                  "", "| gamma_n | f (Hz) | spread, mean | spread, largest | centre of mass, mean | largest | stationary |",
                  "|---|---|---|---|---|---|---|"]
        lines += [f"| {r['gamma_n']:g} | {r['f']:g} | {r['spread_mean_mm']:.1f} | {r['spread_max_mm']:.1f} | "
                  f"{r['com_mean_mm']:.1f} | {r['com_max_mm']:.1f} | {r['converged']} |" for r in expansion]
        lines.append("")
    if missing:
        lines += [f"**Verdict: not decided:** {', '.join(missing)} not computed yet.", ""]
    elif any(r.startswith("has too few") for r in readings):
        lines += ["**Verdict: not decided:** too few accepted cases for a trend.", ""]
    else:
        words = "confirmed" if all(r.startswith("falls") for r in readings) else \
            "not confirmed: the energy at resonance does not fall with both gammas"
        lines += [f"**Verdict: {words}.** Rule: confirmed if the total at resonance falls with gamma_n and with "
                  "gamma_t over the accepted damped cases: a weighted slope beyond two standard errors where a line "
                  "fits, a fall at every step where it does not.", ""]
    return lines


def claim7(folder):
    lines = ["## Claim 7: the bed is a lumped mass below 18 Hz and a gas above", "",
             "> The bed behaves as a dense lumped mass for 0 < f < 18 Hz at the optimum height and becomes gas-like",
             "> at high frequency (Fig. 2b-d at 5.5, 14.5, 21 Hz).", ""]
    rows = read(folder, "claim7")
    if rows is None:
        return lines + not_yet("claim 7's traces")
    rest = rows[0]
    lines += ["Over the recorded cycles at each frequency (claim7.csv, mm):", "",
              "| f (Hz) | spread, mean | spread, largest | centre of mass above the floor, mean | largest | "
              "mean spread / at the lowest f | stationary |", "|---|---|---|---|---|---|---|"]
    lines += [f"| {r['f']:g} | {r['spread_mean_mm']:.1f} | {r['spread_max_mm']:.1f} | {r['com_mean_mm']:.1f} | "
              f"{r['com_max_mm']:.1f} | {r['spread_mean_mm'] / rest['spread_mean_mm']:.2f} | {r['converged']} |"
              for r in rows]
    gas = [r["f"] for r in rows if r["spread_mean_mm"] > 2 * rest["spread_mean_mm"]]
    lines += ["", f"Rule: the bed is called gas-like where its mean spread exceeds twice its value at {rest['f']:g} Hz, "
              "where it rests on the floor (its mean solid fraction then halved, as from a packing's 0.6 to 0.3). "
              + (f"Gas-like from {min(gas):g} Hz on (at {', '.join(f'{f:g}' for f in gas)} Hz)."
                 if gas else "It is not gas-like at any traced frequency.")]
    boundary = min(gas) if gas else None
    holds = boundary is not None and 17 <= boundary <= 19 and all(r["f"] in gas for r in rows if r["f"] >= boundary)
    lines += ["", f"**Verdict: {verdict(holds, not flagged(rows))}.** Rule: confirmed if the bed is gas-like at every "
              "traced frequency from one between 17 and 19 Hz on, at none below it, and every trace is of a stationary "
              "point.", ""]
    return lines


def statement8(folder):
    lines = ["## Statement 8: at the optimum the response does not depend on the grains' material", "",
             "> At optimal working conditions the damper's response does not depend on the grains' material",
             "> properties (the abstract).", ""]
    rows = read(folder, "materials")
    if rows is None:
        return lines + not_yet("the material-properties runs")
    reference = {r["f"]: r for r in rows if (r["young_ratio"], r["mu"]) == (1.0, 0.3) and r["converged"]}
    lines += ["Against the reference steel grains (E = 200 GPa, mu = 0.3) at each frequency run, over the accepted",
              "points: the largest relative difference of z_amp and of the energy, and the largest in combined",
              "standard errors.", "",
              "| grains | z_amp: largest difference | (s.e.) | energy: largest difference | (s.e.) | flagged |",
              "|---|---|---|---|---|---|"]
    agree, all_resolved = True, True
    for young, mu in sorted({(r["young_ratio"], r["mu"]) for r in rows} - {(1.0, 0.3)}):
        group = [r for r in rows if (r["young_ratio"], r["mu"]) == (young, mu)]
        used = [r for r in group if r["converged"] and r["f"] in reference]
        if not used:
            lines.append(f"| E x {young:g}, mu = {mu:g} | - | - | - | - | {len(flagged(group))} |")
            all_resolved = False
            continue
        columns = []
        for field in ("z_amp", "E_grains"):
            relative = [r[field] / reference[r["f"]][field] - 1 for r in used]
            apart = [abs(r[field] - reference[r["f"]][field]) / combined(r[f"{field}_error"],
                                                                        reference[r["f"]][f"{field}_error"])
                     for r in used]
            columns += [f"{100 * max(relative, key=abs):+.1f} %", f"{max(apart):.1f}"]
            agree = agree and not any(differs(r[field], r[f"{field}_error"], reference[r["f"]][field],
                                              reference[r["f"]][f"{field}_error"]) for r in used)
            all_resolved = all_resolved and all(resolved(r[field], r[f"{field}_error"]) for r in used)
        all_resolved = all_resolved and not flagged(group)
        lines.append(f"| E x {young:g}, mu = {mu:g} | " + " | ".join(columns) + f" | {len(flagged(group))} |")
    lines.append("")
    resonance = read(folder, "materials_resonance")
    if resonance:
        lines += ["At resonance (materials_resonance.csv):", "",
                  "| grains | f_r (Hz) | z_r (mm) | total (J) | stationarity |", "|---|---|---|---|---|"]
        lines += [f"| E x {c['young_ratio']:g}, mu = {c['mu']:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | "
                  f"{pm(c['z_r'], c['z_r_std'], 1e3)} | {pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} | "
                  f"{state(c)} |" for c in resonance]
        base = [c for c in resonance if (c["young_ratio"], c["mu"]) == (1.0, 0.3)]
        if base:
            for c in resonance:
                agree = agree and not (c["converged"] and differs(c["z_r"], c["z_r_std"], base[0]["z_r"],
                                                                  base[0]["z_r_std"]))
                all_resolved = all_resolved and c["converged"] and resolved(c["z_r"], c["z_r_std"])
        lines.append("")
    lines += [f"**Verdict: {verdict(agree, all_resolved)}.** Rule: confirmed if no material's z_amp or energy differs "
              "from the reference's at any frequency run, nor its z_r at resonance.", ""]
    return lines


def start_cost(folder):
    lines = ["## What a stationary point costs, by start", ""]
    rows = read(folder, "start_cost")
    if rows is None:
        return lines + not_yet("the start-cost sweep")
    lines += ["Fig. 3a's reference set at its frequencies, from the linear steady state of M + m_p (pdem's default)",
              "and from the zero-restitution model's stationary state (`run.start`):", "",
              "| start | accepted | mean cycles per accepted point | median |", "|---|---|---|---|"]
    by_start = {}
    for r in rows:
        by_start.setdefault(r["run_start"], {})[r["f"]] = r
    for start, points in by_start.items():
        cycles = [r["cycles"] for r in points.values() if r["converged"]]
        lines.append(f"| {start} | {len(cycles)} of {len(points)} | "
                     + (f"{statistics.mean(cycles):.1f} | {statistics.median(cycles):.0f} |" if cycles else "- | - |"))
    if len(by_start) == 2:
        linear, other = by_start["linear"], by_start["zero-restitution"]
        off = [f"{f:g} Hz ({(r['z_amp'] / linear[f]['z_amp'] - 1) * 100:+.1f} %)" for f, r in sorted(other.items())
               if f in linear and r["converged"] and linear[f]["converged"]
               and differs(r["z_amp"], r["z_amp_error"], linear[f]["z_amp"], linear[f]["z_amp_error"])]
        lines += ["", "The accepted points' z_amp from the two starts differs at: " + (", ".join(off) or "no frequency")
                  + "."]
    return lines + [""]


def tolerance_of(folder):
    tolerances = []
    for path in folder.glob("*.csv"):
        with open(path) as handle:
            tolerances += [float(row["tolerance"]) for row in csv.DictReader(handle) if row.get("tolerance")]
    return max(tolerances) if tolerances else TOLERANCE


def main():
    global TOLERANCE
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=ROOT / "paper" / "results")
    parser.add_argument("--report", type=Path, default=ROOT / "paper" / "REPORT.md")
    parser.add_argument("--quick", action="store_true", help="the results are a quick run's (it says so)")
    args = parser.parse_args()
    folder = (args.results / "figures").resolve()
    TOLERANCE = tolerance_of(folder)
    lines = ["# The paper's claims, checked with pdem", "",
             "Generated by `paper/write_report.py` from the CSVs of the figures (do not edit by hand): the claims of",
             "Sánchez, Rosenthal and Pugnaloni, \"Universal response of optimal granular damping devices\", as",
             "`docs/paper.md` lists them, each with its numbers and a verdict by the rule stated with it.", ""]
    lines += the_run(folder, args.quick)
    for section in (claim1, claim2, claim3, claim4, claim5, claim6, claim7, statement8, start_cost):
        lines += section(folder)
    args.report.write_text("\n".join(lines))
    print(f"paper: report in {args.report}")


if __name__ == "__main__":
    main()
