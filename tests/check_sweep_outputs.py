# SPDX-License-Identifier: MIT
"""A sweep's CSV and JSON agree: same points, same fields, same numbers to
round-off of the CSV's 17 significant digits; the CSV has one header line
(numpy.genfromtxt(names=True) reads it), and the JSON gives every column's unit. Usage: check_sweep_outputs.py PDEM SCENE"""
import csv
import json
import math
import subprocess
import sys
import tempfile

import numpy

pdem = sys.argv[1]
with tempfile.TemporaryDirectory() as out:
    subprocess.run([pdem, "sweep", sys.argv[2], "--f", "8,15", "--grid", "enclosure.dashpot=5,10",
                    "--set", "run.tolerance=1e-3", "--out", out], check=True, capture_output=True)
    with open(f"{out}/sweep.json") as handle:
        document = json.load(handle)
    points, units = document["points"], document["units"]
    with open(f"{out}/sweep.csv") as handle:
        rows = list(csv.DictReader(handle))  # one header line: the names
    # The usual readers take that line as the names and the next as data.
    table = numpy.genfromtxt(f"{out}/sweep.csv", delimiter=",", names=True, dtype=None, encoding="utf-8")
    assert table["f"].tolist() == [8.0, 15.0, 8.0, 15.0], table["f"]
checked = 0
expected_units = {"index": "-", "enclosure.dashpot": "N s/m", "f": "Hz", "z_amp": "m", "E_coll": "J/cycle",
                  "ledger_residual": "J", "M_eff": "kg", "dt": "s", "converged": "-", "error": "-"}
for key, unit in expected_units.items():
    assert units[key] == unit, (key, units[key], unit)
assert all(units.values()), [k for k, u in units.items() if not u]
assert set(units) == set(rows[0]), set(units) ^ set(rows[0])
checked += len(expected_units)
assert len(rows) == len(points) == 4, (len(rows), len(points))
for row, point in zip(rows, points):
    assert set(row) == set(point), set(row) ^ set(point)
    for key, text in row.items():
        value = point[key]
        if isinstance(value, bool):
            assert text == ("true" if value else "false"), (key, text, value)
        elif isinstance(value, str):
            assert text == value, (key, text, value)
        elif value is None:
            assert text == ("" if key == "error" else "nan"), (key, text)
        else:
            assert math.isclose(float(text), float(value), rel_tol=1e-15, abs_tol=0.0), (key, text, value)
        checked += 1
print(f"{checked} passed, 0 failed")
