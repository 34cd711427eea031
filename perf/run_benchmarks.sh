#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs pdem's benchmark suite (bench/) and saves the results, with the
# machine's description, as JSON under perf/results/; then plots the cost per
# particle-step against N (perf/plot_benchmarks.py).
#   perf/run_benchmarks.sh [REPETITIONS]   (default 5; medians are reported)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
repetitions=${1:-5}
"$root/scripts/setup.sh"
"$root/scripts/build"
build=${PDEM_BUILD_DIR:-$root/build}
stamp=$(date -u +%Y%m%dT%H%M%SZ)
out="$root/perf/results"
mkdir -p "$out"
# Google Benchmark separates context entries with commas: none inside the values.
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1) with $(nproc) cores and $(free -g | awk '/Mem:/{print $2}') GiB"
kernel="$("$build/driver/pdem" --version | tr -d ',;')"
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo +changes)"
echo "machine: $machine"
for suite in bench_damper bench_bed; do
  "$build/bench/$suite" --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
    --benchmark_context="machine=$machine,kernel=$kernel,commit=$commit,command=perf/run_benchmarks.sh $repetitions" \
    --benchmark_out="$out/$suite-$stamp.json.tmp" --benchmark_out_format=json
  mv "$out/$suite-$stamp.json.tmp" "$out/$suite-$stamp.json"
done
/usr/bin/python3 "$root/perf/plot_benchmarks.py" "$out/bench_bed-$stamp.json" "$out/bench_bed-$stamp.png"
echo "results: $out/*-$stamp.json and $out/bench_bed-$stamp.png"
