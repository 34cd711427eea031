#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# pdem check: an unchanged result passes, a perturbed one fails (exit 1), and
# what is not a pdem result is refused (exit 2).
#   check_pdem_check.sh PDEM SCENES_DIR
set -u
pdem=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

expect_code() {  # expect_code CODE WHAT ARGS...
  local code=$1 what=$2
  shift 2
  checks=$((checks + 1))
  timeout 300 "$pdem" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then
    echo "FAIL: $what: pdem $* exited $got, not $code"
    tail -5 "$work/out" "$work/err"
    failures=$((failures + 1))
  fi
}

# A sweep of grains (two cases of ten grains, stationary at default settings
# within 55 to 85 cycles, 0.1 % standard errors) and the empty enclosure.
"$pdem" sweep "$scenes/paper-optimum.toml" --f 15 --grid grains.seed=1,2 --set grains.count=10 \
  --out "$work/grains" >/dev/null 2>&1 || {
  echo "FAIL: the reference sweep did not run"
  exit 1
}
"$pdem" run "$scenes/paper-empty.toml" --f 14 --out "$work/empty" >/dev/null 2>&1
expect_code 0 "an unchanged sweep" check "$work/grains/sweep.json"
expect_code 0 "an unchanged run" check "$work/empty/run.json"
grep -q "the check passes" "$work/out" || {
  echo "FAIL: no verdict line"
  failures=$((failures + 1))
}

# The same results with one field moved well beyond its uncertainty.
perturb() {  # perturb IN OUT FIELD FACTOR
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
src, dst, field, factor = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
d = json.load(open(src))
d["points"][-1][field] *= factor
json.dump(d, open(dst, "w"))
PY
}
perturb "$work/empty/run.json" "$work/z.json" z_amp 1.1
expect_code 1 "z_amp 10 % off" check "$work/z.json"
grep -q "z_amp.*FAIL" "$work/out" || {
  echo "FAIL: the table does not mark z_amp"
  failures=$((failures + 1))
}
perturb "$work/grains/sweep.json" "$work/e.json" E_dashpot 1.2
expect_code 1 "E_dashpot 20 % off" check "$work/e.json" --points 1

# Not a result, or a point it does not have.
echo '{"meta": {}}' >"$work/bad.json"
expect_code 2 "a JSON that is no result" check "$work/bad.json"
expect_code 2 "a missing file" check "$work/none.json"
expect_code 2 "a point it lacks" check "$work/empty/run.json" --points 5

# A run from a state file cannot be rerun from what the result holds.
few=(--set grains.count=10 --set run.max_cycles=3 --set run.block_cycles=1 --f 15)
"$pdem" run "$scenes/paper-optimum.toml" "${few[@]}" --write-state "$work/state.xyz" >/dev/null 2>&1
"$pdem" run "$scenes/paper-optimum.toml" "${few[@]}" --state "$work/state.xyz" --out "$work/from_state" >/dev/null 2>&1
expect_code 2 "a run from a state file" check "$work/from_state/run.json"

echo "$((checks - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
