#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Hostile and careless use of the pdem CLI (issue 14's cases): every command
# ends within its timeout, never by a signal, with the exit code that means
# its outcome (2: bad input naming the key or argument, 1: a failed run naming
# the cause), and leaves no partial, unsafe or NaN output.
#   cli_hostile_input.sh PDEM SCENES_DIR
set -u
pdem=$1
scenes=$2
optimum=$scenes/paper-optimum.toml
empty=$scenes/paper-empty.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
checks=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect CODE WORDS ARGS...: pdem ARGS exits with CODE within 120 s and its
# stderr mentions WORDS.
expect() {
  local code=$1 words=$2
  shift 2
  checks=$((checks + 1))
  local err got
  err=$(timeout 120 "$pdem" "$@" 2>&1 >/dev/null)
  got=$?
  if [ "$got" -ne "$code" ] || ! grep -q -- "$words" <<<"$err"; then
    fail "pdem $* -> exit $got (expected $code mentioning '$words'): $(tail -c 400 <<<"$err")"
  fi
}

# 1. The cell count of a box far larger than its grains overflowed an int and the list build read past the cells.
expect 0 "" run "$optimum" --set grains.count=2 --set enclosure.side=13.52 --set enclosure.height=6.76 \
  --set run.max_cycles=15

# 2. --plot passes the output folder to the plot script as an argument, never through a shell.
checks=$((checks + 1))
timeout 120 "$pdem" sweep "$empty" --f 15 --set run.max_cycles=15 --plot --out "$work/inj'\$(touch PWNED)'x" \
  >/dev/null 2>&1
[ -e PWNED ] && fail "sweep --plot ran a command from the output folder's name"

# 3. Output files are never written through a planted symbolic link, at the final name or a temporary one.
checks=$((checks + 1))
mkdir -p linked
echo original >target
ln -s "$work/target" linked/run.csv
for pid in $(seq $$ $(($$ + 200))); do ln -sf "$work/target" "linked/run.csv.tmp-$pid"; done
timeout 120 "$pdem" run "$empty" --f 15 --out linked >/dev/null 2>&1
[ "$(cat target)" = original ] || fail "a symbolic link in the output folder had its target overwritten"
[ -L linked/run.csv ] && fail "run.csv is still the planted link, not the result"

# 4. Values that gave wrong or non-finite results with exit 0.
expect 2 "run.dt" run "$empty" --set run.dt=1 --f 15
expect 2 "--f" run "$empty" --f nan
expect 2 "--f" run "$empty" --f inf
expect 2 "--f" trace "$empty" --f nan
expect 2 "drive.amplitude" run "$empty" --set drive.amplitude=1e300
expect 2 "enclosure.mass" run "$empty" --set enclosure.mass=1e300
expect 2 "run.settle_max_time" run "$optimum" --set run.settle_max_time=1e300
expect 2 "given twice" sweep "$empty" --f 15 --grid grains.seed=1,2 --grid grains.seed=1,2
expect 2 "--angle" collide --v0 1 --angle nan
expect 2 "--vt" collide --v0 1 --vt inf
expect 2 "not a regular file" run /dev/zero --f 15
mkfifo fifo
expect 2 "not a regular file" run fifo --f 15
mkdir folder_scene
expect 2 "directory" run folder_scene --f 15

# 5. Under a file-size limit, rewriting an output folder leaves its old files as they were.
checks=$((checks + 1))
timeout 120 "$pdem" run "$empty" --f 15 --out limited >/dev/null 2>&1
before=$(cat limited/run.csv limited/run.json limited/cycles.csv | md5sum)
(
  ulimit -f 1
  timeout 120 "$pdem" run "$empty" --f 14 --out limited >/dev/null 2>&1
  echo $? >limited_code
)
[ "$(cat limited_code)" -eq 1 ] || fail "a write past the file-size limit exited $(cat limited_code), not 1"
[ "$(cat limited/run.csv limited/run.json limited/cycles.csv | md5sum)" = "$before" ] || fail "a failed write changed the old output"
ls -A limited | grep -qv '^\(run\.\(csv\|json\)\|cycles\.csv\)$' && fail "a failed write left a temporary file: $(ls -A limited)"

# 6. A result that cannot be printed is a failed run.
checks=$((checks + 1))
timeout 60 "$pdem" collide --v0 1 --json >/dev/full 2>/dev/null
code=$?
[ "$code" -eq 1 ] || fail "collide --json > /dev/full exited $code, not 1"

# 7. An unusable output folder is refused before the computation, and nothing is created.
echo a file >a_file
expect 2 "not a folder" run "$optimum" --out a_file
expect 2 "--out" run "$optimum" --out /dev/full/x
expect 2 "--out" run "$optimum" --out "$(printf 'x%.0s' $(seq 300))"
expect 2 "--out" demo --out a_file
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders
  mkdir read_only && chmod 555 read_only
  expect 2 "cannot create" run "$optimum" --out read_only/out
fi

# 8. Conversions to integers that overflowed gave nonsense step counts.
expect 2 "run.max_steps" collide --v0 1 --set run.dt=1e-300
expect 2 "100000 values" sweep "$empty" --f 1:10000:1e-300

# 10. An enclosure too light for the time step is refused up front, naming its keys.
expect 2 "enclosure.mass" run "$optimum" --set enclosure.mass=1e-9

# 11. Requests without end: refused up front with the key named.
expect 2 "--steps-per-contact" collide --v0 1 --steps-per-contact 1e9
expect 2 "run.max_steps" run "$optimum" --set grains.mass=1e-30
expect 2 "run.max_steps" resonance "$optimum" --set grains.mass=1e-30
expect 2 "run.max_steps" model zero-restitution "$optimum" --f 15 --set grains.mass=1e-30
expect 2 "contact.kn" run "$optimum" --set contact.kn=1e20
expect 2 "enclosure.side" run "$optimum" --set grains.count=20 --set enclosure.side=100

# 11b. The wall-time bound: a run past run.max_wall_time stops as a failed run (exit 1), naming the key, and
# writes nothing.
expect 1 "run.max_wall_time" run "$optimum" --set run.max_wall_time=0.5 --set run.max_cycles=10000 \
  --set run.tolerance=1e-9 --out wall
expect 1 "run.max_wall_time" sweep "$optimum" --f 10,15 --set run.max_wall_time=0.5 --set run.max_cycles=10000 \
  --set run.tolerance=1e-9 --out wall
expect 1 "run.max_wall_time" collide --v0 1 --steps-per-contact 1e5 --set run.max_wall_time=1e-6
checks=$((checks + 1))
[ -e wall ] && fail "a run stopped at run.max_wall_time left its output folder"
expect 2 "run.max_wall_time" run "$optimum" --set run.max_wall_time=-1

# 13a. A sweep point that fails (here a case whose contact is so soft that its automatic time step
# overlaps the grains too deeply) is named and flagged; the other points are kept and the exit code is 1.
checks=$((checks + 1))
err=$(timeout 120 "$pdem" sweep "$optimum" --f 15 --grid contact.kn=4.02e9,1e3 --set grains.count=20 \
  --set run.max_cycles=15 --out failing 2>&1 >/dev/null)
code=$?
[ "$code" -eq 1 ] || fail "a sweep with a failed point exited $code (expected 1): $(tail -c 400 <<<"$err")"
grep -q "sweep point 1 (f = 15 Hz, contact.kn = 1e3)" <<<"$err" || fail "the failed point is not named: $err"
python3 - failing <<'PY' || fail "the failed point's outputs"
import csv, json, sys
points = json.load(open(sys.argv[1] + "/sweep.json"))["points"]
assert [p["error"] is None for p in points] == [True, False], points
assert points[0]["z_amp"] > 0 and points[1]["z_amp"] is None and "contact.kn = 1e3" in points[1]["error"], points
rows = list(csv.DictReader(open(sys.argv[1] + "/sweep.csv")))
assert [r["error"] == "" for r in rows] == [True, False] and rows[1]["z_amp"] == "" and float(rows[0]["z_amp"]) > 0
PY
# The same in a resonance sweep: the failed case is named and flagged, the other searched.
expect 1 "sweep case 1 (contact.kn = 1e3)" sweep "$optimum" --resonance --grid contact.kn=4.02e9,1e3 \
  --set grains.count=20 --set run.max_cycles=15 --grid-points 3 --df 1 --out failing_resonance
checks=$((checks + 1))
python3 - failing_resonance <<'PY' || fail "the failed case's outputs"
import json, sys
cases = json.load(open(sys.argv[1] + "/resonance.json"))["cases"]
assert cases[0]["error"] is None and cases[0]["f_r"] > 0 and "contact.kn = 1e3" in cases[1]["error"], cases
assert "f_r" not in cases[1]
PY
# A shard writes its points even when every one failed: pdem merge needs every shard.
expect 1 "sweep point 0" sweep "$optimum" --f 15 --grid contact.kn=1e3 --set grains.count=20 --shard 1/1 \
  --out shard_failed
checks=$((checks + 1))
[ -s shard_failed/sweep.json ] || fail "a shard whose every point failed wrote no sweep.json"
# Every point failed: nothing to write, exit 1.
expect 1 "every point of the sweep failed" sweep "$optimum" --f 15 --grid contact.kn=1e3 --set grains.count=20 \
  --out all_failed
checks=$((checks + 1))
[ -e all_failed ] && fail "a sweep whose every point failed left an output folder"

# 13. A long key is not echoed in full.
checks=$((checks + 1))
long_key=$(printf 'k%.0s' $(seq 5000))
err=$("$pdem" run "$empty" --set "grains.$long_key=1" 2>&1 >/dev/null)
[ "${#err}" -lt 2000 ] || fail "an unknown key of 5000 characters gave a message of ${#err} characters"

# 14. Issue 26's input defects: each used to run, or to run with something else than typed, with exit 0.
q="--set run.max_cycles=15"
# An empty string passed as 0 in every number option; an empty path or shard was taken as not given.
expect 2 "--clearance: must be a number" resonance "$optimum" --model zero-restitution --clearance ""
expect 2 "--vt: must be a number" collide --v0 1 --vt ""
expect 2 "--out: must not be empty" run "$empty" $q --out ""
expect 2 "--write-state: must not be empty" run "$empty" $q --write-state ""
expect 2 "--shard: must not be empty" sweep "$empty" --f 15 $q --shard ""
# --df without --resonance was ignored; a trailing comma dropped a value; a line break or '#' in a value
# split a CSV row or swallowed the rest as a TOML comment.
expect 2 "--df belongs to a resonance sweep" sweep "$empty" --f 15 --df 0.5 $q
expect 2 "a value is empty" sweep "$empty" --f 15 --grid grains.seed=1, $q
expect 2 "a value is empty" sweep "$empty" --f 15 --grid grains.seed=1,,2 $q
expect 2 'without a line break' sweep "$empty" --f 15 --grid $'grains.seed=1\n,2' $q
expect 2 "'#' comment" run "$empty" $q --set 'drive.amplitude=0.001 # c'
expect 2 "'#' comment" sweep "$empty" --f 15 --grid 'grains.seed=1 # x,2' $q
expect 2 "'#' comment" run "$empty" $q --set 'drive.mode="prescribed" # c'
expect 0 "" run "$empty" $q --set $'drive.mode=\t"prescribed"'
expect 2 "must be a whole number from 0 (got '010')" check missing.json --points 010
# Messages that named the problem wrongly.
expect 2 "got the floating-point number 250.0" run "$empty" $q --set grains.count=250.0
expect 2 "three numbers (got '12:18')" sweep "$empty" --f 12:18
expect 2 "(got '15:16:1')" sweep "$empty" --resonance --f 15:16:1 $q
expect 2 "must be a whole number from 0 (got '-1')" check missing.json --points -1
expect 2 "--shard expects K/N" sweep "$empty" --f 15 $q --shard -1/2
# merge over one of its shards destroyed it; check reran repeated points.
"$pdem" sweep "$empty" --f 15,16 --shard 1/2 $q --out merge_s1 >/dev/null 2>&1
"$pdem" sweep "$empty" --f 15,16 --shard 2/2 $q --out merge_s2 >/dev/null 2>&1
expect 2 "is one of the shards" merge merge_s1 merge_s2 --out merge_s1
expect 2 "is one of the shards" merge merge_s1 merge_s2 --out ./merge_s2/
checks=$((checks + 1))
[ "$(python3 -c 'import json; print(len(json.load(open("merge_s1/sweep.json"))["points"]))')" = 1 ] ||
  fail "a refused merge changed the shard it was pointed at"
"$pdem" merge merge_s1 merge_s2 --out merged_12 >/dev/null 2>&1
expect 2 "point 0 is named more than once" check merged_12/sweep.json --points 0 0
python3 -c 'import json; j = json.load(open("merged_12/sweep.json")); j["points"] += j["points"][:1]; json.dump(j, open("repeated.json", "w"))'
expect 2 "holds point 0 more than once" check repeated.json
# A FIFO as --write-state became a regular file; a state over one of --out's files replaced the result;
# a rewritten output lost its permissions; a failed state write left new results beside the old state.
mkfifo state_fifo
expect 2 "not a regular file" run "$empty" $q --write-state state_fifo
checks=$((checks + 1))
[ -p state_fifo ] || fail "--write-state replaced a FIFO by a regular file"
expect 2 "is one of the run's outputs" run "$empty" $q --out state_out --write-state state_out/run.csv
expect 2 "is one of the run's outputs" run "$empty" $q --out state_out --write-state ./state_out/../state_out/cycles.csv
"$pdem" run "$empty" $q --out kept_mode >/dev/null 2>&1
chmod 600 kept_mode/run.json
"$pdem" run "$empty" $q --out kept_mode >/dev/null 2>&1
checks=$((checks + 1))
[ "$(stat -c %a kept_mode/run.json)" = 600 ] || fail "a rewritten run.json lost its mode 600"
# (16 KiB: more than run.json, about 7 kB, less than the state of 100 grains, about 30 kB.)
"$pdem" run "$optimum" $q --set grains.count=100 --out state_first --write-state state_size.xyz >/dev/null 2>&1
checks=$((checks + 1))
[ "$(stat -c %s state_first/run.json)" -lt 16000 ] && [ "$(stat -c %s state_size.xyz)" -gt 17000 ] ||
  fail "the state-first case's sizes no longer straddle its 16 KiB limit"
before=$(md5sum <state_first/run.json)
checks=$((checks + 1))
(ulimit -f 16; "$pdem" run "$optimum" $q --set grains.count=100 --set grains.seed=2 --out state_first \
  --write-state state_first/grains.xyz >/dev/null 2>&1) && fail "a state write past the file-size limit exited 0"
checks=$((checks + 1))
[ "$(md5sum <state_first/run.json)" = "$before" ] || fail "a failed state write left a new run.json"
# pdem check accepted references it cannot compare with: another schema, impossible indices, a missing
# scene section (rerun at the defaults), and a ledger residual of 1e300 that let any residual pass.
python3 - merged_12/sweep.json <<'PY'
import json, sys
good = json.load(open(sys.argv[1]))
def variant(name, change):
    j = json.loads(json.dumps(good))
    change(j)
    json.dump(j, open(name, "w"))
variant("schema_999.json", lambda j: j["meta"].update(schema_version=999))
variant("schema_text.json", lambda j: j["meta"].update(schema_version="one"))
variant("index_negative.json", lambda j: j["points"][0].update(index=-1))
variant("index_fraction.json", lambda j: j["points"][0].update(index=1.5))
variant("no_grains.json", lambda j: j["meta"]["scene_resolved"].pop("grains"))
variant("ledger_1e300.json", lambda j: j["points"][0].update(ledger_residual_ratio=1e300))
PY
expect 2 "schema_version must be 2" check schema_999.json
expect 2 "schema_version must be 2" check schema_text.json
expect 2 "index must be a whole number" check index_negative.json
expect 2 "index must be a whole number" check index_fraction.json
expect 2 "no \[grains\] section" check no_grains.json
checks=$((checks + 1))
"$pdem" check ledger_1e300.json 2>/dev/null | grep -q "|ledger_residual_ratio|.*FAIL" ||
  fail "a reference's ledger residual of 1e300 was not a failed field"
# A state file's pdem_floor was read by std::stod: trailing text and hexadecimal passed; a key ending in
# pdem_floor= before the real one hid it.
"$pdem" run "$optimum" $q --set grains.count=20 --write-state state_ok.xyz >/dev/null 2>&1
sed '2s/pdem_floor=[^ ]*/pdem_floor=-0.00108abc/' state_ok.xyz >state_trailing.xyz
sed '2s/pdem_floor=[^ ]*/pdem_floor=0x1/' state_ok.xyz >state_hex.xyz
sed '2s/ pdem_floor=/ xpdem_floor=1 pdem_floor=/' state_ok.xyz >state_prefixed_key.xyz
expect 2 "state_trailing.xyz, line 2: pdem_floor must be a finite decimal number" run "$optimum" $q \
  --set grains.count=20 --state state_trailing.xyz
expect 2 "state_hex.xyz, line 2: pdem_floor must be a finite decimal number" run "$optimum" $q \
  --set grains.count=20 --state state_hex.xyz
expect 0 "" run "$optimum" $q --set grains.count=20 --state state_prefixed_key.xyz
# bench read run.max_wall_time only between repetitions: one of 1e9 steps ran for hours.
expect 1 "run.max_wall_time = 2 s" bench "$empty" --steps 1000000000 --repetitions 1 --set run.max_wall_time=2
# --out at a dangling link said "cannot create the folder: File exists"; a run ended by SIGINT or SIGTERM
# left the --out folder it had created behind, empty.
ln -s "$work/no_such_folder" dangling_out
expect 2 "symbolic link to a folder that does not exist" run "$empty" $q --out dangling_out
for signal in INT TERM; do
  checks=$((checks + 1))
  timeout -s $signal 3 "$pdem" run "$optimum" --out "interrupted_$signal" >/dev/null 2>&1
  [ $? -eq 124 ] || fail "the run to be ended by SIG$signal ended otherwise"
  [ -e "interrupted_$signal" ] && fail "a run ended by SIG$signal left its new --out folder behind"
done
# ... but a signal its caller ignores stays ignored (nohup, a shell script's background job).
checks=$((checks + 1))
(
  trap '' HUP
  "$pdem" run "$optimum" --set grains.count=100 $q --out ignored_hup >/dev/null 2>&1 &
  sleep 1
  kill -HUP $! 2>/dev/null
  wait $!
)
[ -s ignored_hup/run.json ] || fail "a run whose SIGHUP was ignored did not finish"
# Two commands writing into one --out at once left model.csv of one beside model.json of the other
# (7 of 60 trials before the folder was locked for the renames).
checks=$((checks + 1))
mixed=0
for trial in $(seq 60); do
  "$pdem" model sdof --f 10 --out concurrent >/dev/null 2>&1 &
  "$pdem" model sdof --f 20 --out concurrent >/dev/null 2>&1
  wait
  csv_f=$(sed -n 2p concurrent/model.csv | cut -d, -f1)  # the first row, after the names
  json_f=$(python3 -c 'import json; print(json.load(open("concurrent/model.json"))["points"][0]["f"])')
  [ "${csv_f%%.*}" = "${json_f%%.*}" ] || mixed=$((mixed + 1))
done
[ "$mixed" -eq 0 ] || fail "two concurrent writers mixed their files in $mixed of 60 trials"
# --plot's script wrote its PNGs and sweep-model.json through planted links, overwriting their targets.
checks=$((checks + 1))
mkdir -p planted_plot
for name in sweep-frf.png sweep-energy.png sweep-model.json; do
  echo original >"victim_$name"
  ln -s "$work/victim_$name" "planted_plot/$name"
done
"$pdem" sweep "$optimum" --f 15 --set grains.count=20 $q --out planted_plot --plot >/dev/null 2>&1
for name in sweep-frf.png sweep-energy.png sweep-model.json; do
  [ "$(cat "victim_$name")" = original ] || fail "--plot wrote $name through a planted link"
  [ -f "planted_plot/$name" ] && [ ! -L "planted_plot/$name" ] || fail "--plot did not write $name in place of the link"
done
# OMP_NUM_THREADS=100000 crashed the commands whose points run in parallel (exit 139): the team is capped
# by the processors.
export OMP_NUM_THREADS=100000
expect 0 "" model zero-restitution --f 10,12
expect 0 "" resonance "$empty" --model zero-restitution --grid-points 5 --df 0.5
expect 0 "" check merged_12/sweep.json
unset OMP_NUM_THREADS
# A state file of a grain far lighter than the scene's: the time step it needs was cast to an integer count
# of settling steps past its range (UBSan); it is refused naming the file and the mass.
printf '1\nLattice="0.03675 0 0 0 0.03675 0 0 0 0.12255" Origin="0 0 0" Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:omega:R:3:radius:R:1:masses:R:1 Time=0 pdem_floor=0 pbc="F F F"\nX 0.018 0.018 0.01 0 0 0 0 0 0 0 0 0 0.003 1e-300\n' >light_grain.xyz
expect 2 "light_grain.xyz.*mass of 1e-300 kg" run "$optimum" $q --set grains.count=1 --state light_grain.xyz
# A scene by name: an installed one is found from any folder; an unknown name is refused with the scenes there.
expect 0 "" model sdof paper-empty --f 10
expect 2 "nor an installed scene of that name.*paper-optimum" run paper-nonesuch --f 10
expect 2 "not a regular file" run .. --f 10
# --help and --version whose text cannot be written are failures, not successes.
checks=$((checks + 1))
"$pdem" --version >/dev/full 2>/dev/null && fail "--version into a full device exited 0"
checks=$((checks + 1))
"$pdem" run --help >/dev/full 2>/dev/null && fail "run --help into a full device exited 0"

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
