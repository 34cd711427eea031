#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Measures two commits of pdem against each other on the same benchmarks, in
# alternating rounds of one run (the machine is shared: only ratios measured
# together mean anything), and writes a table of medians to
# perf/results/LABEL-STAMP.md. The defaults compare the neighbour-list
# layouts: bdbeff0, the last commit with the list per grain (a grain's
# neighbours contiguous, one register of them at a time: a j-vectorised loop
# with sums across lanes), against the checkout's commit with the
# neighbour-slot-major list (one grain per lane).
#   [BED_FILTER=REGEX] [DAMPER_FILTER=REGEX] perf/compare_commits.sh [BEFORE] [AFTER] [ROUNDS] [LABEL]
#   (defaults: bdbeff0 HEAD 3 list-layouts; the filters pick Google Benchmark
#   names, by default the bed at N = 1e4 and 1e5 and the damper's
#   all-features step, scalar and widest vector kernel)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
before=${1:-bdbeff0}
after=${2:-HEAD}
rounds=${3:-3}
label=${4:-list-layouts}
work=$(mktemp -d)
cleanup() {
  for name in before after; do git -C "$root" worktree remove --force "$work/$name" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
for name in before after; do
  commit=$([ "$name" = before ] && echo "$before" || echo "$after")
  git -C "$root" worktree add --detach "$work/$name" "$commit" >/dev/null 2>&1
  cmake -S "$work/$name" -B "$work/$name/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/$name/build" -j "$(nproc)" --target bench_bed bench_damper >/dev/null
done
bed_filter=${BED_FILTER:-'bed_step/N:(10000|100000)/isa:(1|3)/threads:1(/|$)'}
# bench_damper's names were damper_step/prescribed:P/variant:V/vector:X
# before they became damper/MODE/ISA/VARIANT: the default matches both, and
# the table below gives the old ones the new names, so that any two commits
# compare.
damper_filter=${DAMPER_FILTER:-'damper_step/prescribed:[01]/variant:0/vector:[01]$|^damper/(spring|prescribed)/[a-z0-9]+/ledger$'}
for round in $(seq "$rounds"); do
  for name in before after; do
    "$work/$name/build/bench/bench_bed" --benchmark_filter="$bed_filter" \
      --benchmark_out="$work/$name-bed-$round.json" --benchmark_out_format=json >/dev/null
    "$work/$name/build/bench/bench_damper" --benchmark_filter="$damper_filter" \
      --benchmark_out="$work/$name-damper-$round.json" --benchmark_out_format=json >/dev/null
  done
done
stamp=$(date -u +%Y%m%dT%H%M%SZ)
mkdir -p "$root/perf/results"
out="$root/perf/results/$label-$stamp.md"
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
/usr/bin/python3 - "$work" "$rounds" "$before" "$(git -C "$root" rev-parse --short "$after")" "$machine" \
  "BED_FILTER='$bed_filter' DAMPER_FILTER='$damper_filter' perf/compare_commits.sh $before $after $rounds $label" "$label" >"$out.tmp" <<'PY'
import glob, json, re, statistics, sys
work, rounds, before, after, machine, command, label = sys.argv[1:]
times = {}
for name in ("before", "after"):
    for path in glob.glob(f"{work}/{name}-*.json"):
        for b in json.load(open(path))["benchmarks"]:
            # Since bench_bed fixed its step counts its names end in /iterations:N; compare by scene.
            scene = re.sub(r"/iterations:\d+", "", b["name"])
            old = re.fullmatch(r"damper_step/prescribed:([01])/variant:([012])/vector:[01]", scene)
            if old:  # the kernel is in the label
                mode = "prescribed" if old.group(1) == "1" else "spring"
                variant = ("ledger", "ledger_no_tangential", "noledger")[int(old.group(2))]
                scene = f"damper/{mode}/{b.get('label', 'unknown')}/{variant}"
            times.setdefault(scene, {}).setdefault(name, []).append(b["real_time"])
            times[scene]["unit"] = b["time_unit"]
title = "Neighbour-list layouts" if label == "list-layouts" else label
detail = " (list per grain) against {} (neighbour-slot-major)" if label == "list-layouts" else " against {}"
print(f"# {title}: {before}" + detail.format(after) + "\n")
print(f"Machine: {machine}. Command: `{command}`. Medians of {rounds} alternating rounds, one thread.\n")
print("| benchmark | before | after | before / after |\n|---|---|---|---|")
for name in sorted(times):
    t = times[name]
    if "before" not in t or "after" not in t:
        continue
    b, a = statistics.median(t["before"]), statistics.median(t["after"])
    print(f"| {name} | {b:.3g} {t['unit']} | {a:.3g} {t['unit']} | {b / a:.2f} |")
PY
mv "$out.tmp" "$out"
echo "results: $out"
cat "$out"
