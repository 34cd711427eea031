# SPDX-License-Identifier: MIT
"""Reading pdem's CSV files: one header line of names, then the rows. pdem
before the CSV change of issue 26 wrote a second header line of units
(their units are now the "units" object of the JSON beside each file); a
first row in which no field is a number is that line, and is skipped, so
that files of either pdem read alike. Imported by plot_trace.py (installed
beside it), perf/check_full_run.py and paper/make_figures.py."""
import csv


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_rows(path):
    """The rows of a pdem CSV file as dicts of strings, keyed by the header's names."""
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    if rows and not any(is_number(value) for value in rows[0].values() if value is not None):
        rows = rows[1:]
    return rows
