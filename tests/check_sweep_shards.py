# SPDX-License-Identifier: MIT
"""A sweep computed as three shards and merged equals the sweep computed
whole, field for field except wall_s, in sweep.json and sweep.csv; pdem merge
refuses what is not all the shares of one sweep (exit 2, nothing written).
Usage: check_sweep_shards.py PDEM SCENE (the empty enclosure: fast points)"""
import csv
import json
import os
import subprocess
import sys
import tempfile

pdem, scene = sys.argv[1], sys.argv[2]
# Two grid values crossed with two zipped pairs, one written as 2.5e0, whose
# text the merged CSV must keep: 4 cases of 3 frequencies.
sweep = [pdem, "sweep", scene, "--f", "8,12,15", "--grid", "enclosure.dashpot=5,10",
         "--zip", "enclosure.spring=20000,21500", "--zip", "enclosure.mass=2.37,2.5e0"]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def run(arguments):
    return subprocess.run(arguments, capture_output=True, text=True)


def load(folder):
    with open(f"{folder}/sweep.json") as handle:
        document = json.load(handle)
    with open(f"{folder}/sweep.csv") as handle:
        rows = list(csv.reader(handle))
    return document, rows


def without_wall_time(document):
    for point in document["points"]:
        del point["wall_s"]
    return document


with tempfile.TemporaryDirectory() as work:
    subprocess.run(sweep + ["--out", f"{work}/whole"], check=True, capture_output=True)
    for k in (1, 2, 3):
        subprocess.run(sweep + ["--shard", f"{k}/3", "--out", f"{work}/share{k}"], check=True, capture_output=True)
    shares = [f"{work}/share{k}" for k in (1, 2, 3)]
    subprocess.run([pdem, "merge", *shares, "--out", f"{work}/merged"], check=True, capture_output=True)
    whole, whole_rows = load(f"{work}/whole")
    merged, merged_rows = load(f"{work}/merged")

    # The shares: point k in share k % 3 + 1, with meta.shard.
    for k in (1, 2, 3):
        share, _ = load(f"{work}/share{k}")
        check([p["index"] for p in share["points"]] == list(range(k - 1, 12, 3)), f"share {k}'s indices")
        check(share["meta"]["shard"] == {"K": k, "N": 3, "points_total": 12}, f"share {k}'s meta.shard")
    check([p["index"] for p in whole["points"]] == list(range(12)), "the whole sweep's indices")
    check(whole["points"][7]["enclosure.dashpot"] == 10 and whole["points"][7]["enclosure.mass"] == 2.37
          and whole["points"][7]["f"] == 12.0, "point 7 is case 2 (dashpot 10, first zip pair) at 12 Hz")

    # JSON: equal except wall_s, meta included; every number exactly.
    check(len(merged["points"]) == 12, "12 merged points")
    compared = 0
    for a, b in zip(without_wall_time(whole)["points"], without_wall_time(merged)["points"]):
        check(a.keys() == b.keys(), f"point {a['index']}'s fields")
        for key in a:
            check(a[key] == b[key], f"point {a['index']}'s {key}: {a[key]} against {b[key]}")
            compared += 1
    # meta.threads.points, the points run side by side, is how one run went, not the sweep's.
    whole_meta = dict(whole["meta"], threads={"kernel": whole["meta"]["threads"]["kernel"]})
    check(whole_meta == merged["meta"], "meta (but meta.threads.points)")
    check(whole.keys() == merged.keys(), "the documents' fields")

    # CSV: equal text except the wall_s column.
    wall = whole_rows[0].index("wall_s")
    check(whole_rows[0][:3] == ["index", "enclosure.dashpot", "enclosure.spring"], "the CSV's first columns")
    check([whole["units"][k] for k in whole_rows[0][:3]] == ["-", "N s/m", "N/m"], "the JSON's units of the columns")
    check(whole_rows[4][whole_rows[0].index("enclosure.mass")] == "2.5e0", "the CSV keeps a value's text")
    check(len(whole_rows) == len(merged_rows) == 13, "13 CSV lines: the names, 12 points")
    for a, b in zip(whole_rows, merged_rows):
        check(a[:wall] + a[wall + 1:] == b[:wall] + b[wall + 1:], f"CSV row {a[0]}")
        compared += len(a) - 1

    # Refusals: each exits 2 with a message naming the problem and writes nothing.
    subprocess.run([pdem, "sweep", scene, "--f", "8,12,16", "--grid", "enclosure.dashpot=5,10",
                    "--zip", "enclosure.spring=20000,21500", "--zip", "enclosure.mass=2.37,2.5e0",
                    "--shard", "3/3", "--out", f"{work}/other"], check=True, capture_output=True)
    refusals = [
        (["merge", shares[0], shares[1]], "shard 3/3 is missing"),
        (["merge", shares[0], shares[1], shares[1], shares[2]], "shard 2/3 is given twice"),
        (["merge", shares[0], shares[1], f"{work}/other"], "differ at /meta/sweep/frequencies/2"),
        (["merge", *shares, f"{work}/whole"], "is not a shard of a sweep"),
        (sweep[1:] + ["--shard", "4/3"], "--shard expects K/N"),
        (sweep[1:] + ["--shard", "0/3"], "--shard expects K/N"),
        (sweep[1:] + ["--zip", "contact.mu=0.1,0.2,0.3"], "enclosure.spring has 2 values, contact.mu has 3"),
        (sweep[1:] + ["--zip", "enclosure.dashpot=1,2"], "enclosure.dashpot is given twice (--grid and --zip)"),
    ]
    for arguments, words in refusals:
        out = f"{work}/refused"
        result = run([pdem, *arguments, "--out", out])
        check(result.returncode == 2 and words in result.stderr,
              f"{' '.join(arguments[:1])} ... {words}: exit {result.returncode}, {result.stderr.strip()}")
        check(not os.path.exists(out), f"{words}: output written despite the error")

for failure in failures:
    print("FAIL", failure)
print(f"{compared} fields compared, {len(refusals)} refusals; {len(failures)} failed")
sys.exit(1 if failures else 0)
