# SPDX-License-Identifier: MIT
"""paper/write_report.py's verdicts on synthetic CSVs whose answer is known:
an energy at resonance constant within its errors while its split changes
is confirmed, and not where it changes beyond them, where the split does not
change, or where one panel of two is missing; errors too large to resolve
it, or a flagged case, give "consistent, not resolved"; a trend that falls
beyond its errors reads "falls", one within them does not; the bed's
gas-like boundary is found where the spread doubles; a U shape is no trend; a missing value is
printed, not a crash; and the numbers printed are the CSV's.
Usage: check_write_report.py REPOSITORY_ROOT"""
import csv
import subprocess
import sys
import tempfile
from pathlib import Path

root = Path(sys.argv[1])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


CASE = ["f_r", "f_r_uncertainty", "resolved", "noise_limited", "z_r", "z_r_std", "E_grains_r", "E_grains_r_std", "E_coll",
        "E_coll_error", "E_fric", "E_fric_error", "stationarity", "converged", "evaluations", "search_cycles", "tolerance",
        "commit"]


def case(key_value, energy, energy_std, collisional=0.5, converged=True, f_r_uncertainty="0.02"):
    """A resonance case: its total energy split collisional : frictional."""
    return [key_value, 15.0, f_r_uncertainty, True, False, 0.032, 1e-4, energy, energy_std, collisional * energy, 0.01,
            (1 - collisional) * energy, 0.01, "stationary" if converged else "transient", converged, 20, 1000, 0.01,
            "abc123"]


def write(folder, name, header, rows):
    with open(folder / f"{name}.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)


def report(cases):
    """The report of a results folder holding the given CSVs."""
    with tempfile.TemporaryDirectory() as tmp:
        figures = Path(tmp) / "figures"
        figures.mkdir()
        for name, (header, rows) in cases.items():
            write(figures, name, header, rows)
        out = Path(tmp) / "REPORT.md"
        subprocess.run([sys.executable, str(root / "paper" / "write_report.py"), "--results", tmp, "--report", str(out)],
                       check=True, capture_output=True)
        return out.read_text()


def section(text, title):
    start = text.index(title)
    end = text.find("\n## ", start + 1)
    return text[start:end if end > 0 else len(text)]


gammas = [0.0, 1000.0, 3660.0, 10000.0]
shares = [0.0, 0.3, 0.5, 0.7]  # the collisional share grows with gamma_n
# Claim 3: a total constant within its errors (7.00 +- 0.05 J) while its split changes, then one 20 % off at one gamma.
constant = [case(g, 7.0 + 0.02 * (-1) ** k, 0.05, shares[k]) for k, g in enumerate(gammas)]
changing = [case(g, 7.0 + (1.4 if g == 10000.0 else 0.0), 0.05, shares[k]) for k, g in enumerate(gammas)]
same_split = [case(g, 7.0 + 0.02 * (-1) ** k, 0.05) for k, g in enumerate(gammas)]
unresolved = [case(g, 7.0 + 0.02 * (-1) ** k, 1.0, shares[k]) for k, g in enumerate(gammas)]
with_flagged = constant[:3] + [case(10000.0, 20.0, 0.05, 0.7, converged=False)]
header = ["contact.gamma_n"] + CASE
text = report({"fig3c": (header, constant), "fig3d": (["contact.gamma_t"] + CASE, constant)})
claim3 = section(text, "## Claim 3")
check("**Verdict: confirmed.**" in claim3, "a total constant within its errors while the split changes is confirmed")
check("7.020 ± 0.100" in claim3, "the report prints the CSV's total and twice its uncertainty")
check("Not computed yet" in section(text, "## Claim 1"), "a missing panel is reported as not computed")
text = report({"fig3c": (header, changing), "fig3d": (["contact.gamma_t"] + CASE, constant)})
check("**Verdict: not confirmed" in section(text, "## Claim 3"), "a total 20 % off at one gamma is not confirmed constant")
text = report({"fig3c": (header, same_split), "fig3d": (["contact.gamma_t"] + CASE, same_split)})
check("**Verdict: not confirmed" in section(text, "## Claim 3"), "a split that does not change is not the claim")
text = report({"fig3c": (header, unresolved), "fig3d": (["contact.gamma_t"] + CASE, unresolved)})
check("consistent, not resolved" in section(text, "## Claim 3"), "errors of 30 % do not confirm")
text = report({"fig3c": (header, with_flagged), "fig3d": (["contact.gamma_t"] + CASE, constant)})
claim3 = section(text, "## Claim 3")
check("Flagged, left out: 1" in claim3 and "consistent, not resolved" in claim3,
      "a flagged case is left out of the comparison and keeps the verdict from 'confirmed'")
text = report({"fig3c": (header, constant)})
check("**Verdict: not decided:** fig3d" in section(text, "## Claim 3"), "one panel of two decides nothing")
# A null uncertainty (a peak at the edge of the range) is reported, not a crash.
nulls = constant[:3] + [case(10000.0, 7.0, "", 0.7, f_r_uncertainty="")]
check("nan" in section(report({"fig3c": (header, nulls)}), "## Claim 3"), "a missing value is printed as nan")

# Claim 6: a total that falls by 1 J per 1000 (errors 0.05 J) and one whose
# fall (0.01 J over the range) is well within its errors.
falling = [case(g, 12.0 - 1e-3 * g, 0.05) for g in gammas]
flat = [case(g, 8.0 - 1e-6 * g + 0.03 * (-1) ** k, 0.3) for k, g in enumerate(gammas)]
text = report({"fig5a": (header, falling), "fig5b": (["contact.gamma_t"] + CASE, falling)})
claim6 = section(text, "## Claim 6")
check("falls" in claim6 and "**Verdict: confirmed.**" in claim6, "a significant fall is read as falling")
text = report({"fig5a": (header, flat), "fig5b": (["contact.gamma_t"] + CASE, falling)})
claim6 = section(text, "## Claim 6")
check("shows no trend" in claim6 and "**Verdict: not confirmed" in claim6, "a fall within the errors is not a trend")
check("not decided" in section(report({"fig5a": (header, falling)}), "## Claim 6"), "one panel of two decides nothing")
# A U-shaped total (down, then up again, each known to 0.01 J) neither falls nor rises.
u_gammas = [500.0, 1000.0, 2000.0, 3660.0, 5000.0, 7500.0, 10000.0]
u_shape = [case(g, e, 0.01) for g, e in zip(u_gammas, (2.2, 1.8, 1.1, 0.9, 1.5, 1.7, 2.1))]
claim6 = section(report({"fig5a": (header, u_shape), "fig5b": (["contact.gamma_t"] + CASE, falling)}), "## Claim 6")
check("neither falling nor rising" in claim6 and "**Verdict: not confirmed" in claim6, "a U shape is not read as a fall")

# Claim 7: the bed's mean spread doubles from 18 Hz on.
expansion = ["f", "spread_mean_mm", "spread_max_mm", "com_mean_mm", "com_max_mm", "converged", "commit"]
rows = [[f, 30.0 if f < 18 else 75.0, 40.0, 20.0, 25.0, True, "abc123"] for f in (5.5, 14.5, 16, 17, 18, 20, 22)]
claim7 = section(report({"claim7": (expansion, rows)}), "## Claim 7")
check("Gas-like from 18 Hz on" in claim7 and "**Verdict: confirmed.**" in claim7, "the boundary at 18 Hz is found")
rows = [[f, 30.0 if f < 15 else 75.0, 40.0, 20.0, 25.0, True, "abc123"] for f in (5.5, 14.5, 16, 17, 18, 20, 22)]
claim7 = section(report({"claim7": (expansion, rows)}), "## Claim 7")
check("Gas-like from 16 Hz on" in claim7 and "not confirmed" in claim7, "a boundary at 16 Hz is not the claim's")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("write_report: every verdict as expected")
