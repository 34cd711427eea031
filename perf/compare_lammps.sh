#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Times LAMMPS (GRANULAR, as Debian ships it: apt-get install lammps) and pdem
# on equivalent scenes, one thread, in alternating rounds of one run, and
# writes the medians to perf/results/lammps-STAMP.md:
#   - the dense bed: perf/lammps/bed.in against bench/bench_bed (N about 1e4, 1e5);
#   - the paper's damper box shaken at 4.5 mm and 15 Hz: perf/lammps/damper.in
#     against bench/bench_damper's prescribed mode, with and without the ledger
#     (LAMMPS keeps none).
# pdem runs its AVX-512 kernel (the benchmarks skip it on processors without).
#   perf/compare_lammps.sh [ROUNDS]   (default 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
command -v lmp >/dev/null || { echo "compare_lammps.sh: needs LAMMPS (apt-get install lammps)" >&2; exit 2; }
"$root/scripts/build" >/dev/null
build=${PDEM_BUILD_DIR:-$root/build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for round in $(seq "$rounds"); do
  for side in 22 47; do  # 10648 and 103823 grains
    (cd "$work" && lmp -in "$root/perf/lammps/bed.in" -var side "$side" -var steps 200 -screen none \
      -log "bed-$side-$round.log")
  done
  (cd "$work" && lmp -in "$root/perf/lammps/damper.in" -var steps 30000 -screen none -log "damper-$round.log")
  "$build/bench/bench_bed" --benchmark_filter='bed_step/N:(10000|100000)/isa:3/threads:1/' \
    --benchmark_out="$work/pdem-bed-$round.json" --benchmark_out_format=json >/dev/null
  "$build/bench/bench_damper" --benchmark_filter='^damper/prescribed/avx512/(ledger|noledger)$' \
    --benchmark_out="$work/pdem-damper-$round.json" --benchmark_out_format=json >/dev/null
done
stamp=$(date -u +%Y%m%dT%H%M%SZ)
mkdir -p "$root/perf/results"
out="$root/perf/results/lammps-$stamp.md"
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
lammps="$(lmp -h | sed -n 2p | tr -s ' ')"
/usr/bin/python3 - "$work" "$rounds" "$machine" "$lammps" >"$out.tmp" <<'PY'
import glob, json, re, statistics, sys
work, rounds, machine, lammps = sys.argv[1:]
def lammps_step(path):
    # The last run is the timed one.
    seconds, steps, atoms = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms",
                                       open(path).read())[-1]
    return float(seconds) / int(steps), int(atoms)
bed = {}
for path in glob.glob(f"{work}/bed-*.log"):
    t, atoms = lammps_step(path)
    bed.setdefault(atoms, []).append(t / atoms * 1e9)
damper = [lammps_step(p)[0] * 1e6 for p in glob.glob(f"{work}/damper-*.log")]
pdem = {}
for path in glob.glob(f"{work}/pdem-*.json"):
    for b in json.load(open(path))["benchmarks"]:
        value = b["time_per_particle_step"] * 1e9 if b["name"].startswith("bed") else b["real_time"]
        # bench_bed names its fixed step count (/iterations:N); the scene is the rest.
        pdem.setdefault(re.sub(r"/iterations:\d+", "", b["name"]), []).append(value)
m = statistics.median
print("# LAMMPS GRANULAR against pdem\n")
print(f"Machine: {machine}, one thread. LAMMPS: {lammps} (`perf/lammps/bed.in`, `perf/lammps/damper.in`: "
      "gran/hertz/history with the paper's law in LAMMPS's Hertz form and a negligible tangential spring). "
      "pdem: `bench/bench_bed`, `bench/bench_damper`, AVX-512 kernel, all features. "
      f"Command: `perf/compare_lammps.sh {rounds}`; medians of {rounds} alternating rounds.\n")
print("## Dense bed (lattice of bench_bed.cpp, walls around, dt = 5e-7 s)\n")
print("About 6 contacts per grain; pdem's N = 1e4 bed has 4.5 (its top layer is incomplete).\n")
print("| grains (LAMMPS / pdem) | LAMMPS ns per particle-step | pdem ns per particle-step (ledger on) | LAMMPS / pdem |")
print("|---|---|---|---|")
for atoms, n in zip(sorted(bed), (10000, 100000)):
    a, b = m(bed[atoms]), m(pdem[f"bed_step/N:{n}/isa:3/threads:1"])
    print(f"| {atoms} / {n} | {a:.1f} | {b:.1f} | {a / b:.2f} |")
print("\n## Damper box shaken at 4.5 mm, 15 Hz (N = 250, gravity)\n")
print("LAMMPS at dt = 1e-6 s after 0.3 s of settling and 3 cycles; pdem at its default dt (0.85 us) after settling and 3 cycles.\n")
print("| pdem variant | LAMMPS us per step | pdem us per step | LAMMPS / pdem |\n|---|---|---|---|")
for variant, name in (("ledger", "all features, ledger on"), ("noledger", "ledger off")):
    b = m(pdem[f"damper/prescribed/avx512/{variant}"])
    print(f"| {name} | {m(damper):.2f} | {b:.2f} | {m(damper) / b:.2f} |")
PY
mv "$out.tmp" "$out"
cat "$out"
