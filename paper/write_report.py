#!/usr/bin/python3
"""paper/REPORT.md from the CSVs that paper/make_figures.py writes: every
number in the report is computed here from them, and every verdict follows
a rule stated next to it, so the report cannot drift from its data nor say
more than it holds.

Usage: write_report.py [--results DIR] [--report FILE] [--quick]
(default: paper/results and paper/REPORT.md). A panel whose CSV is missing
is reported as not computed yet."""
import argparse
import csv
import math
import statistics
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OPTIMUM_HEIGHT = 0.12255
# Differences are called significant beyond 3 combined standard errors:
# a report compares many pairs, and 2 would flag one pair in twenty by chance.
SIGNIFICANT = 3.0
# and only where larger than the accuracy the points are run to
# (run.tolerance: 1 % in the full run, 5 % in the quick one; main sets it).
TOLERANCE = 0.01


def differs(a, a_error, b, b_error):
    """Whether two values differ, significantly and by more than TOLERANCE."""
    return abs(a - b) > SIGNIFICANT * combined(a_error, b_error) and abs(a - b) > TOLERANCE * 0.5 * abs(a + b)


def number(text):
    if text in ("True", "False"):
        return text == "True"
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


def mm(value):
    return f"{1e3 * value:.2f}"


def pm(value, error, scale=1.0, digits=2):
    """value +- two standard errors."""
    return f"{scale * value:.{digits}f} ± {2 * scale * error:.{digits}f}"


def combined(a, b):
    return math.hypot(a, b)


def weighted_trend(x, y, e):
    """Weighted least-squares slope of y against x and its standard error;
    the errors are scaled up by sqrt(chi^2 / dof) where the line does not
    fit within them, so the trend's uncertainty includes the scatter.
    None with fewer than three values: no trend can be told from scatter."""
    if len(set(x)) < 3:
        return None
    w = [1.0 / max(v, 1e-300) ** 2 for v in e]
    sw = sum(w)
    mx = sum(wi * xi for wi, xi in zip(w, x)) / sw
    my = sum(wi * yi for wi, yi in zip(w, y)) / sw
    sxx = sum(wi * (xi - mx) ** 2 for wi, xi in zip(w, x))
    slope = sum(wi * (xi - mx) * (yi - my) for wi, xi, yi in zip(w, x, y)) / sxx
    chi2 = sum(wi * (yi - my - slope * (xi - mx)) ** 2 for wi, xi, yi in zip(w, x, y))
    dof = max(1, len(x) - 2)
    return slope, math.sqrt(1.0 / sxx) * max(1.0, math.sqrt(chi2 / dof))


def constant_fit(y, e):
    """The weighted mean, chi^2 per degree of freedom, and how many values lie
    beyond SIGNIFICANT standard errors of the mean."""
    w = [1.0 / max(v, 1e-300) ** 2 for v in e]
    mean = sum(wi * yi for wi, yi in zip(w, y)) / sum(w)
    chi2 = sum(wi * (yi - mean) ** 2 for wi, yi in zip(w, y))
    outside = sum(abs(yi - mean) > SIGNIFICANT * ei for yi, ei in zip(y, e))
    return mean, chi2 / max(1, len(y) - 1), outside


def trend_words(slope, slope_error):
    if slope is None:
        return "has too few values for a trend"
    if slope < -2 * slope_error:
        return "falls"
    if slope > 2 * slope_error:
        return "rises"
    return "shows no trend beyond two standard errors"


def spread(values):
    mean = statistics.mean(values)
    return (max(values) - min(values)) / mean if mean else 0.0


def not_yet(panels):
    return [f"Not computed yet: {panels} (their CSVs are not in this run's results).", ""]


def flagged(rows):
    return [r for r in rows if not r["converged"]]


def the_run(folder, quick):
    lines = ["## The run behind it", ""]
    parts = read(folder.parent, "parts") or []
    commits = set()
    for path in sorted((folder).glob("*.csv")):
        with open(path) as handle:
            for row in csv.DictReader(handle):
                if row.get("commit"):
                    commits.add(row["commit"])
    kind = "quick run (`scripts/paper --quick`: 5 % tolerance, fewer points)" if quick else \
        "full run (`scripts/paper`: pdem's default stationarity settings, f_r to 0.05 Hz)"
    where = folder.relative_to(ROOT) if folder.is_relative_to(ROOT) else folder
    lines += [f"A {kind}; the figures and the CSVs every number here comes from are in `{where}`.", ""]
    if quick:
        lines += ["A quick run checks that every panel can be made: its verdicts rest on two to five points a panel,",
                  "each to 5 %, and stand for nothing more; the full run's report is `paper/REPORT.md`.", ""]
    if commits:
        lines += [f"pdem commit of every point: {', '.join(sorted(commits))}"
                  + (" (more than one: the parts were not run from one commit)" if len(commits) > 1 else "") + ".", ""]
    if parts:
        total = sum(p["wall_s"] for p in parts)
        cpus = sorted({f"{p['cpu']} ({int(p['host_cores'])} cores, {int(p['jobs'])} jobs)" for p in parts})
        lines += [f"Computation: {len(parts)} part(s), {total / 3600:.2f} h of wall time in all, on {'; '.join(cpus)}.",
                  ""]
    lines += ["Conventions: z_amp is the mean over the measured cycles of each cycle's half range of the enclosure's",
              "motion; \"energy\" is what the grains dissipate per cycle, collisional plus frictional. Every ±",
              "is two standard errors: the correlation-corrected standard error of the point's mean and the",
              "transient it reports left, in quadrature (docs/stationarity.md); at resonance also what f_r's",
              f"uncertainty moves the value by. Two values are said to differ where they are more than {SIGNIFICANT:g}",
              f"combined standard errors and more than {100 * TOLERANCE:g} % (the points' run.tolerance) apart.",
              "\"Flagged\" points did not pass the stationarity test within run.max_cycles.", ""]
    return lines


def claim1(folder):
    lines = ["## Claim 1: there is an optimum height", "",
             "> There is an optimum enclosure height (0.12255 m for N = 250) at which the resonant amplitude is",
             "> smallest (Fig. 2a).", ""]
    scan, model = read(folder, "fig2a_scan"), read(folder, "fig2a_scan_model")
    if scan is None:
        return lines + not_yet("Fig. 2a's scan")
    lines += ["| L_z (m) | f_r (Hz) | z_r (mm) | stationarity |", "|---|---|---|---|"]
    lines += [f"| {c['L_z']:g} | {c['f_r']:.2f} ± {c['f_r_uncertainty']:.2f} | {pm(c['z_r'], c['z_r_std'], 1e3)} | "
              f"{c['stationarity']} |" for c in scan]
    best = min(scan, key=lambda c: c["z_r"])
    others = [c for c in scan if c is not best]
    apart = [(c["z_r"] - best["z_r"]) / combined(c["z_r_std"], best["z_r_std"]) for c in others]
    higher = all(differs(c["z_r"], c["z_r_std"], best["z_r"], best["z_r_std"]) for c in others)
    below = [c["L_z"] for c in scan if c["L_z"] < best["L_z"]]
    above = [c["L_z"] for c in scan if c["L_z"] > best["L_z"]]
    lines += ["", f"Smallest z_r: {pm(best['z_r'], best['z_r_std'], 1e3)} mm at L_z = {best['L_z']:g} m; the other "
              f"heights lie {min(apart):.1f} to {max(apart):.1f} combined standard errors above it."]
    if model:
        m = min(model, key=lambda c: c["z_r"])
        lines.append(f"The zero-restitution model (16 heights) has its smallest z_r, {mm(m['z_r'])} mm, at L_z = "
                     f"{m['L_z']:g} m (clearance {mm(m['clearance'])} mm).")
    bracket = f"between {max(below):g} and {min(above):g} m" if below and above else "at the edge of the scan"
    verdict = ("confirmed" if best["L_z"] == OPTIMUM_HEIGHT and higher
               else "consistent, not resolved" if best["L_z"] == OPTIMUM_HEIGHT else "not confirmed")
    lines += ["", f"**Verdict: {verdict}.** Rule: confirmed if the smallest z_r is at 0.12255 m and every other height's",
              f"differs from it. The scan locates the optimum only {bracket}, its neighbouring heights.", ""]
    return lines


def fig3a_sets(rows):
    sets = {}
    for r in rows:
        sets.setdefault((r["gamma_n"], r["gamma_t"]), []).append(r)
    return sets


def claim2(folder):
    lines = ["## Claim 2: at the optimum the FRF does not depend on gamma", "",
             "> At the optimum height, N = 250, the FRF is the same for a wide range of gamma_n and gamma_t,",
             "> including gamma_n = 0 and gamma_t = 0; with gamma_n = gamma_t = 0 there is no attenuation, only the",
             "> shift to the M + m_p resonance (Fig. 3a).", ""]
    rows = read(folder, "fig3a")
    if rows is None:
        return lines + not_yet("Fig. 3a")
    sets = fig3a_sets(rows)
    damped = [s for s in sets if s != (0.0, 0.0)]
    frequencies = sorted({r["f"] for r in rows})
    lines += ["Per frequency, over the four damped sets " + ", ".join(f"({gn:g}, {gt:g})" for gn, gt in damped)
              + ": the spread (max - min) / mean of z_amp, and the largest difference between two sets in combined",
              "standard errors.", "", "| f (Hz) | z_amp, mean (mm) | spread | largest difference (s.e.) | flagged |",
              "|---|---|---|---|---|"]
    significant = []
    for f in frequencies:
        points = [next(r for r in sets[s] if r["f"] == f) for s in damped]
        z = [p["z_amp"] for p in points]
        worst = max(abs(a["z_amp"] - b["z_amp"]) / combined(a["z_amp_error"], b["z_amp_error"])
                    for i, a in enumerate(points) for b in points[i + 1:])
        if any(differs(a["z_amp"], a["z_amp_error"], b["z_amp"], b["z_amp_error"])
               for i, a in enumerate(points) for b in points[i + 1:]):
            significant.append((f, spread(z)))
        lines.append(f"| {f:g} | {mm(statistics.mean(z))} | {100 * spread(z):.1f} % | {worst:.1f} | "
                     f"{len(flagged(points))} |")
    largest = max(spread([next(r for r in sets[s] if r["f"] == f)["z_amp"] for s in damped]) for f in frequencies)
    lines.append("")
    elastic = sets.get((0.0, 0.0))
    if elastic:
        peak = max(elastic, key=lambda r: r["z_amp"])
        lines.append(f"The elastic bed (gamma_n = gamma_t = 0): {len(flagged(elastic))} of {len(elastic)} points "
                     f"flagged (drawn open); its largest z_amp is {mm(peak['z_amp'])} mm at {peak['f']:g} Hz.")
    verdict = "confirmed" if not significant else "not confirmed at every frequency"
    lines += ["", f"**Verdict: {verdict}.** Rule: confirmed if no two damped sets differ at any frequency. "
              f"Largest spread: {100 * largest:.1f} %; frequencies where two sets differ: "
              + (", ".join(f"{f:g} Hz ({100 * s:.1f} %)" for f, s in significant) or "none") + ".", ""]
    return lines


def at_resonance_table(cases, key, label):
    lines = [f"| {label} | f_r (Hz) | z_r (mm) | E_coll (J) | E_fric (J) | total (J) | stationarity |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| {c[key]:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | {pm(c['z_r'], c['z_r_std'], 1e3)} | "
              f"{pm(c['E_coll'], c['E_coll_sem'], digits=3)} | {pm(c['E_fric'], c['E_fric_sem'], digits=3)} | "
              f"{pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} | {c['stationarity']} |" for c in cases]
    return lines


def energy_constancy(cases):
    e = [c["E_grains_r"] for c in cases]
    errors = [c["E_grains_r_std"] for c in cases]
    mean, chi2, outside = constant_fit(e, errors)
    outside = sum(differs(v, ve, mean, 0.0) for v, ve in zip(e, errors))
    return mean, chi2, outside, spread(e)


def claim3(folder):
    lines = ["## Claim 3: the energy per cycle does not depend on gamma, while its split does", "",
             "> The total energy dissipated per cycle is independent of gamma_n and gamma_t even though its split",
             "> between the collisional and frictional modes changes (Fig. 3b-d).", ""]
    panels = [(name, key, read(folder, name)) for name, key in (("fig3c", "contact.gamma_n"), ("fig3d", "contact.gamma_t"))]
    if all(rows is None for _, _, rows in panels):
        return lines + not_yet("Figs. 3c and 3d")
    verdicts = []
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name} (N = 250, L_z = 0.12255 m), at each case's f_r:", ""]
        lines += at_resonance_table(cases, key, key.split(".")[1]) + [""]
        mean, chi2, outside, s = energy_constancy(cases)
        share = [c["E_coll"] / (c["E_coll"] + c["E_fric"]) for c in cases if c["E_coll"] + c["E_fric"] > 0]
        lines += [f"Total: weighted mean {mean:.3f} J, spread {100 * s:.1f} %, chi^2 per degree of freedom about "
                  f"the mean {chi2:.1f}, {outside} of {len(cases)} cases differ from it. The collisional "
                  f"share runs from {100 * min(share):.0f} to {100 * max(share):.0f} %.", ""]
        verdicts.append(outside == 0)
    verdict = "confirmed" if all(verdicts) else "not confirmed: the total depends on gamma beyond its uncertainty"
    lines += [f"**Verdict: {verdict}.** Rule: confirmed if no case's total differs from the weighted mean of its "
              "panel while the split changes.", ""]
    return lines


def claim4(folder):
    lines = ["## Claim 4: the zero-restitution model reproduces the DEM", "",
             "> The zero-restitution single-particle model reproduces the DEM FRF and energy per cycle (Fig. 3a, 3b).",
             ""]
    rows, model = read(folder, "fig3a"), read(folder, "fig3a_model")
    if rows is None or model is None:
        return lines + not_yet("Fig. 3a and the model")
    reference = sorted(fig3a_sets(rows)[(3660.0, 10980.0)], key=lambda r: r["f"])
    lines += ["The reference set (3660, 10980) against the model at the nearest of its frequencies (0.05 Hz apart):",
              "", "| f (Hz) | DEM z_amp (mm) | model cycle mean / DEM | DEM energy (J) | model E_imp / DEM | model period |",
              "|---|---|---|---|---|---|"]
    ratios, energy_ratios = [], []
    for r in reference:
        m = min(model, key=lambda p: abs(p["f"] - r["f"]))
        z_ratio = m["z_amp_cycle_mean"] / r["z_amp"]
        e_ratio = m["E_imp"] / r["E_grains"] if r["E_grains"] > 0 else float("nan")
        ratios.append((r["f"], z_ratio))
        energy_ratios.append((r["f"], e_ratio))
        lines.append(f"| {r['f']:g} | {pm(r['z_amp'], r['z_amp_error'], 1e3)} | {z_ratio:.3f} | "
                     f"{pm(r['E_grains'], r['E_grains_error'], digits=3)} | {e_ratio:.3f} | {int(m['period'])} |")
    within = [f for f, q in ratios if abs(q - 1) <= 0.05]
    e_within = [f for f, q in energy_ratios if abs(q - 1) <= 0.10]
    worst = max(ratios, key=lambda t: abs(t[1] - 1))
    lines += ["", f"z_amp within 5 % at {len(within)} of {len(ratios)} frequencies (worst {worst[1]:.3f} at "
              f"{worst[0]:g} Hz); the energy within 10 % at {len(e_within)} of {len(energy_ratios)}.", "",
              "**Verdict: " + ("confirmed" if len(within) == len(ratios) else "partly confirmed") +
              ".** Rule: confirmed if the model's cycle-mean amplitude is within 5 % of the DEM's at every frequency "
              "(5 %: the model is a different system, a point mass, not a measurement of this one).", ""]
    return lines


def claim5(folder):
    lines = ["## Claim 5: at constant m_p, N > 100 is universal and small N is not", "",
             "> At constant m_p = 0.227 kg, for N > 100 the resonant amplitude does not depend on gamma_n or",
             "> gamma_t; for small N it falls as either grows (Fig. 4).", ""]
    panels = [(n, k, read(folder, n)) for n, k in (("fig4a", "contact.gamma_n"), ("fig4b", "contact.gamma_t"))]
    if all(rows is None for _, _, rows in panels):
        return lines + not_yet("Figs. 4a and 4b")
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name}: z_r (mm) against {key.split('.')[1]}, and its weighted trend:", "",
                  "| N | z_r: smallest to largest gamma | spread | trend (mm per 1000) | reading |", "|---|---|---|---|---|"]
        for count in sorted({c["N"] for c in cases}):
            group = sorted([c for c in cases if c["N"] == count], key=lambda c: c[key])
            trend = weighted_trend([c[key] for c in group], [c["z_r"] for c in group], [c["z_r_std"] for c in group])
            lines.append(f"| {int(count)} | " + ", ".join(mm(c["z_r"]) for c in group)
                         + f" | {100 * spread([c['z_r'] for c in group]):.1f} % | "
                         + (pm(1e6 * trend[0], 1e6 * trend[1]) if trend else "-") + f" | {trend_words(*(trend or (None, 0)))} |")
        lines.append("")
    lines += ["**Verdict:** read per N above. Rule: a trend is called falling or rising where the weighted slope is "
              "beyond two of its standard errors (scaled by the scatter about the line).", ""]
    return lines


def claim6(folder):
    lines = ["## Claim 6: in a tall box the energy depends on gamma and falls as it grows", "",
             "> In a tall enclosure (L_z = 0.282 m, N = 250) the bed is gas-like and the dissipated energy depends",
             "> on gamma_n and gamma_t, decreasing as they grow (Fig. 5).", ""]
    panels = [(n, k, read(folder, n)) for n, k in (("fig5a", "contact.gamma_n"), ("fig5b", "contact.gamma_t"))]
    if all(rows is None for _, _, rows in panels):
        return lines + not_yet("Figs. 5a and 5b")
    readings = []
    for name, key, cases in panels:
        if cases is None:
            lines += not_yet(name)
            continue
        lines += [f"{name}, at each case's f_r:", ""] + at_resonance_table(cases, key, key.split(".")[1]) + [""]
        damped = [c for c in cases if c[key] > 0]
        trend = weighted_trend([c[key] for c in damped], [c["E_grains_r"] for c in damped],
                               [c["E_grains_r_std"] for c in damped])
        mean, chi2, outside, s = energy_constancy(cases)
        words = trend_words(*(trend or (None, 0)))
        readings.append(words)
        slope = f" (weighted slope {pm(1e3 * trend[0], 1e3 * trend[1], digits=3)} J per 1000)" if trend else ""
        lines += [f"The total at resonance {words} with {key.split('.')[1]} > 0{slope}; spread {100 * s:.1f} %, "
                  f"{outside} of {len(cases)} cases differ from the weighted mean {mean:.3f} J.", ""]
    seeds = read(folder, "claim6_seeds")
    if seeds:
        lines += ["Three seeds at two gamma_n (claim6_seeds.csv):", "",
                  "| gamma_n | f_r (Hz) | total at f_r (J) |", "|---|---|---|"]
        lines += [f"| {c['contact.gamma_n']:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | "
                  f"{pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} |" for c in seeds]
        lines.append("")
    fixed = read(folder, "fig5c")
    if fixed:
        lines += ["At fixed frequencies (fig5c.csv), the total (J) against each gamma:", "",
                  "| varied | f (Hz) | values, smallest to largest gamma | reading |", "|---|---|---|---|"]
        for varied in ("gamma_n", "gamma_t"):
            for f in sorted({r["f"] for r in fixed}):
                group = sorted([r for r in fixed if r["varied"] == varied and r["f"] == f and r["gamma"] > 0],
                               key=lambda r: r["gamma"])
                if len(group) < 3:
                    continue
                trend = weighted_trend([r["gamma"] for r in group], [r["E_grains"] for r in group],
                                       [r["E_grains_error"] for r in group])
                lines.append(f"| {varied} | {f:g} | " + ", ".join(f"{r['E_grains']:.3f}" for r in group)
                             + f" | {trend_words(*(trend or (None, 0)))} |")
        lines.append("")
    expansion = read(folder, "fig5c_expansion")
    if expansion:
        lines += ["The bed's expansion there (fig5c_expansion.csv, mm): mean and largest spread from the lowest to the",
                  "highest grain centre, mean and largest height of the centre of mass above the floor.", "",
                  "| gamma_n | spread, mean | spread, largest | centre of mass, mean | centre of mass, largest |",
                  "|---|---|---|---|---|"]
        lines += [f"| {r['gamma_n']:g} | {r['spread_mean_mm']:.1f} | {r['spread_max_mm']:.1f} | {r['com_mean_mm']:.1f} | "
                  f"{r['com_max_mm']:.1f} |" for r in expansion]
        lines.append("")
    if any(r.startswith("has too few") for r in readings):
        verdict = "not decided: too few cases for a trend"
    elif readings and all(r == "falls" for r in readings):
        verdict = "confirmed"
    else:
        verdict = "not confirmed: the energy at resonance does not fall with both gammas"
    lines += [f"**Verdict: {verdict}.** Rule: confirmed if the total at resonance falls significantly with gamma_n "
              "and with gamma_t (weighted slopes over the damped cases).", ""]
    return lines


def claim7(folder):
    lines = ["## Claim 7: the bed is a lumped mass below 18 Hz and a gas above", "",
             "> The bed behaves as a dense lumped mass for 0 < f < 18 Hz at the optimum height and becomes gas-like",
             "> at high frequency (Fig. 2b-d at 5.5, 14.5, 21 Hz).", ""]
    rows = read(folder, "claim7")
    if rows is None:
        return lines + not_yet("claim 7's traces")
    rest = rows[0]
    lines += ["Over 3 stationary cycles at each frequency (claim7.csv, mm):", "",
              "| f (Hz) | spread, mean | spread, largest | centre of mass above the floor, mean | largest | "
              "mean spread / at the lowest f |", "|---|---|---|---|---|---|"]
    lines += [f"| {r['f']:g} | {r['spread_mean_mm']:.1f} | {r['spread_max_mm']:.1f} | {r['com_mean_mm']:.1f} | "
              f"{r['com_max_mm']:.1f} | {r['spread_mean_mm'] / rest['spread_mean_mm']:.2f} |" for r in rows]
    expanded = [r["f"] for r in rows if r["spread_mean_mm"] > 2 * rest["spread_mean_mm"]]
    lines += ["", f"Rule: the bed is called gas-like where its mean spread exceeds twice its value at {rest['f']:g} Hz, "
              "where it rests on the floor (its mean solid fraction then halved, as from a packing's 0.6 to 0.3). "
              + (f"Gas-like from {min(expanded):g} Hz on (frequencies: {', '.join(f'{f:g}' for f in expanded)})."
                 if expanded else "It is not gas-like at any traced frequency.")]
    boundary = min(expanded) if expanded else None
    verdict = ("confirmed" if boundary is not None and 17 <= boundary <= 19 and all(r["f"] in expanded for r in rows
                                                                                    if r["f"] >= boundary)
               else "not confirmed as stated")
    lines += ["", f"**Verdict: {verdict}.** Rule: confirmed if the bed is gas-like at every traced frequency from one "
              "between 17 and 19 Hz on, and at none below it.", ""]
    return lines


def statement8(folder):
    lines = ["## Statement 8: at the optimum the response does not depend on the grains' material", "",
             "> At optimal working conditions the damper's response does not depend on the grains' material",
             "> properties (the abstract).", ""]
    rows, reference_rows = read(folder, "materials"), read(folder, "fig3a")
    if rows is None or reference_rows is None:
        return lines + not_yet("the material-properties runs")
    reference = {r["f"]: r for r in fig3a_sets(reference_rows)[(3660.0, 10980.0)]}
    lines += ["Against the reference steel grains (E = 200 GPa, mu = 0.3) at each frequency run: the largest",
              "relative difference of z_amp and of the energy, and the largest in combined standard errors.", "",
              "| grains | z_amp: largest difference | (s.e.) | energy: largest difference | (s.e.) | flagged |",
              "|---|---|---|---|---|---|"]
    agree = True
    for young, mu in sorted({(r["young_ratio"], r["mu"]) for r in rows} - {(1.0, 0.3)}):
        group = [r for r in rows if (r["young_ratio"], r["mu"]) == (young, mu) and r["f"] in reference]
        dz = [(r["z_amp"] / reference[r["f"]]["z_amp"] - 1,
               abs(r["z_amp"] - reference[r["f"]]["z_amp"]) / combined(r["z_amp_error"], reference[r["f"]]["z_amp_error"]))
              for r in group]
        de = [(r["E_grains"] / reference[r["f"]]["E_grains"] - 1,
               abs(r["E_grains"] - reference[r["f"]]["E_grains"])
               / combined(r["E_grains_error"], reference[r["f"]]["E_grains_error"])) for r in group]
        agree = agree and not any(differs(r["z_amp"], r["z_amp_error"], reference[r["f"]]["z_amp"],
                                          reference[r["f"]]["z_amp_error"]) for r in group)
        lines.append(f"| E x {young:g}, mu = {mu:g} | {100 * max(dz, key=lambda t: abs(t[0]))[0]:+.1f} % | "
                     f"{max(s for _, s in dz):.1f} | {100 * max(de, key=lambda t: abs(t[0]))[0]:+.1f} % | "
                     f"{max(s for _, s in de):.1f} | {len(flagged(group))} |")
    lines.append("")
    resonance = read(folder, "materials_resonance")
    if resonance:
        lines += ["At resonance (materials_resonance.csv):", "",
                  "| grains | f_r (Hz) | z_r (mm) | total (J) |", "|---|---|---|---|"]
        lines += [f"| E x {c['young_ratio']:g}, mu = {c['mu']:g} | {c['f_r']:.3f} ± {c['f_r_uncertainty']:.3f} | "
                  f"{pm(c['z_r'], c['z_r_std'], 1e3)} | {pm(c['E_grains_r'], c['E_grains_r_std'], digits=3)} |"
                  for c in resonance]
        lines.append("")
    lines += [f"**Verdict: {'confirmed' if agree else 'not confirmed at every frequency'}.** Rule: confirmed if no "
              "material's z_amp differs from the reference's at any frequency run.", ""]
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
        by_start.setdefault(r["run_start"], []).append(r)
    for start, group in by_start.items():
        cycles = [r["cycles"] for r in group if r["converged"]]
        lines.append(f"| {start} | {len(cycles)} of {len(group)} | {statistics.mean(cycles):.1f} | "
                     f"{statistics.median(cycles):.0f} |")
    if len(by_start) == 2:
        linear = {r["f"]: r for r in by_start["linear"]}
        off = [f"{r['f']:g} Hz ({(r['z_amp'] / linear[r['f']]['z_amp'] - 1) * 100:+.1f} %)"
               for r in by_start["zero-restitution"] if r["f"] in linear
               and differs(r["z_amp"], r["z_amp_error"], linear[r["f"]]["z_amp"], linear[r["f"]]["z_amp_error"])]
        lines += ["", "z_amp from the two starts differs at: " + (", ".join(off) or "no frequency") + "."]
    return lines + [""]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=ROOT / "paper" / "results")
    parser.add_argument("--report", type=Path, default=ROOT / "paper" / "REPORT.md")
    parser.add_argument("--quick", action="store_true", help="the results are a quick run's")
    args = parser.parse_args()
    global TOLERANCE
    TOLERANCE = 0.05 if args.quick else 0.01
    folder = (args.results / "figures").resolve()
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
