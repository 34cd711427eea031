#!/usr/bin/env bash
# Times the dense bed in LAMMPS (GRANULAR, as Debian ships it: apt-get install
# lammps) and in pdem (bench/bench_bed, AVX-512 or the widest kernel, one
# thread), in alternating rounds of one run, and writes the medians to
# perf/results/lammps-bed-STAMP.md. The LAMMPS scene is perf/lammps/bed.in.
#   perf/compare_lammps.sh [ROUNDS]   (default 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
command -v lmp >/dev/null || { echo "compare_lammps.sh: needs LAMMPS (apt-get install lammps)" >&2; exit 2; }
"$root/scripts/build" >/dev/null
build=${PDEM_BUILD_DIR:-$root/build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
steps=200
for round in $(seq "$rounds"); do
  for side in 22 47; do  # 10648 and 103823 grains
    (cd "$work" && lmp -in "$root/perf/lammps/bed.in" -var side "$side" -var steps "$steps" -log none -screen none \
      -log "lammps-$side-$round.log")
  done
  "$build/bench/bench_bed" --benchmark_filter='bed_step/N:(10000|100000)/isa:3/threads:1$' \
    --benchmark_out="$work/pdem-$round.json" --benchmark_out_format=json >/dev/null
done
stamp=$(date -u +%Y%m%dT%H%M%SZ)
mkdir -p "$root/perf/results"
out="$root/perf/results/lammps-bed-$stamp.md"
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
lammps="$(lmp -h | sed -n 2p | tr -s ' ')"
/usr/bin/python3 - "$work" "$rounds" "$steps" "$machine" "$lammps" >"$out.tmp" <<'PY'
import glob, json, re, statistics, sys
work, rounds, steps, machine, lammps = sys.argv[1:]
lmp = {}
for path in glob.glob(f"{work}/lammps-*.log"):
    text = open(path).read()
    # The second run is the timed one (the first, 20 steps, warms up).
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", text)[-1]
    seconds, n_steps, atoms = float(loop[0]), int(loop[1]), int(loop[2])
    lmp.setdefault(atoms, []).append(seconds / n_steps / atoms * 1e9)
pdem = {}
for path in glob.glob(f"{work}/pdem-*.json"):
    for b in json.load(open(path))["benchmarks"]:
        pdem.setdefault(int(b["name"].split("N:")[1].split("/")[0]), []).append(b["time_per_particle_step"] * 1e9)
print("# Dense bed: LAMMPS GRANULAR against pdem\n")
print(f"Machine: {machine}, one thread. LAMMPS: {lammps}, `perf/lammps/bed.in` "
      f"(periodic lattice, {steps} timed steps). pdem: `bench/bench_bed` (walled lattice, AVX-512 kernel, ledger on). "
      f"Command: `perf/compare_lammps.sh {rounds}`; medians of {rounds} alternating rounds; "
      "6.0 contacts per grain, except pdem's N = 1e4 bed (4.5: its top layer is incomplete).\n")
print("| grains (LAMMPS / pdem) | LAMMPS ns per particle-step | pdem ns per particle-step | LAMMPS / pdem |\n|---|---|---|---|")
for (la, pa) in zip(sorted(lmp), sorted(pdem)):
    a, b = statistics.median(lmp[la]), statistics.median(pdem[pa])
    print(f"| {la} / {pa} | {a:.1f} | {b:.1f} | {b and a / b:.2f} |")
PY
mv "$out.tmp" "$out"
cat "$out"
