# SPDX-License-Identifier: MIT
"""pdem bench writes Google Benchmark's JSON: the fields its tools read, one
entry per repetition with the steps asked for, aggregates that are the
repetitions' median and mean, per-step times that agree with the rate, and
the settling and list builds apart; bad input is refused with exit 2 and
nothing written. Usage: check_pdem_bench.py PDEM SCENE"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

pdem, scene = sys.argv[1], sys.argv[2]
checks = failures = 0


def check(condition, what):
    global checks, failures
    checks += 1
    if not condition:
        failures += 1
        print(f"FAIL: {what}")


with tempfile.TemporaryDirectory() as work:
    # A bed that moves enough to rebuild its list (the shaken box of prescribed mode), briefly.
    run = subprocess.run([pdem, "bench", scene, "--set", "grains.count=60", "--set", "drive.mode=prescribed",
                          "--set", "run.settle_max_time=0.1", "--set", "run.threads=1", "--steps", "3000",
                          "--repetitions", "3", "--out", f"{work}/b"], capture_output=True, text=True)
    check(run.returncode == 0, f"pdem bench exits 0 ({run.returncode}: {run.stderr[-400:]})")
    document = json.loads(run.stdout)
    with open(f"{work}/b/bench.json") as handle:
        check(json.load(handle) == document, "bench.json is the document printed")
    context, entries = document["context"], document["benchmarks"]
    for key in ("date", "host_name", "executable", "num_cpus", "library_build_type", "cpu_model", "pdem"):
        check(key in context, f"context.{key}")
    check(context["pdem"]["schema_version"] == 2 and context["pdem"]["grains"] == 60, "context.pdem is pdem's meta")
    names = [e["name"] for e in entries]
    isa = context["pdem"]["instruction_set"]
    base = f"damper/prescribed/{isa}/ledger"
    check(names[:5] == [f"{base}/drive"] * 3 + [f"{base}/drive_median", f"{base}/drive_mean"], f"names {names}")
    check(names[-1] == f"{base}/settle", "the settle entry last")
    for e in entries:
        for key in ("name", "run_name", "run_type", "iterations", "real_time", "cpu_time", "time_unit"):
            check(key in e, f"{e['name']}.{key}")
    drive = [e for e in entries if e["run_type"] == "iteration" and e["name"].endswith("/drive")]
    check([e["repetition_index"] for e in drive] == [0, 1, 2], "repetition indices")
    check(all(e["iterations"] == 3000 and e["time_unit"] == "ns" and e["real_time"] > 0 for e in drive),
          "3000 steps a repetition, ns per step")
    # items_per_second is particle-steps per second: grains * 1e9 / (ns per step), to round-off.
    check(all(abs(e["items_per_second"] * e["real_time"] / (60 * 1e9) - 1) < 1e-9 for e in drive),
          "items_per_second agrees with real_time")
    median = next(e for e in entries if e.get("aggregate_name") == "median")
    mean = next(e for e in entries if e.get("aggregate_name") == "mean")
    times = [e["real_time"] for e in drive]
    check(abs(median["real_time"] - statistics.median(times)) <= 1e-12 * median["real_time"], "the median")
    check(abs(mean["real_time"] - statistics.mean(times)) <= 1e-12 * mean["real_time"], "the mean")
    check(median["run_name"] == f"{base}/drive" and median["iterations"] == 3, "the aggregate's run_name, iterations")
    builds = sum(e["list_builds"] for e in drive)
    build_entries = [e for e in entries if e["name"] == f"{base}/list_build"]
    check(builds > 0 and len(build_entries) == 1 and build_entries[0]["iterations"] == builds,
          f"the list builds ({builds}) reported apart")
    check(all(0 <= e["list_build_share"] < 1 for e in drive), "list_build_share is a share")
    settle = entries[-1]
    check(settle["iterations"] == 1 and settle["time_unit"] == "s" and settle["real_time"] > 0, "the settle entry")

    # Bad input: exit 2, a message naming the option, nothing written.
    for arguments, words in ((["--steps", "-1"], "--steps"), (["--repetitions", "0"], "--repetitions"),
                             (["--f", "nan"], "--f"), (["--set", "run.max_steps=100"], "run.max_steps")):
        bad = subprocess.run([pdem, "bench", scene, "--set", "grains.count=20", "--out", f"{work}/bad"] + arguments,
                             capture_output=True, text=True)
        check(bad.returncode == 2 and words in bad.stderr, f"{arguments}: exit {bad.returncode}, {bad.stderr[-300:]}")
        check(not os.path.exists(f"{work}/bad"), f"{arguments} wrote nothing")

print(f"{checks - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
