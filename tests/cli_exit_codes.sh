#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The pdem CLI refuses bad input with exit code 2 and a message naming the
# problem, and prints the documented JSON fields on success.
set -u
pdem=$1
failures=0

expect_refusal() {  # expect_refusal WORDS ARGS...
  local words=$1; shift
  local err
  err=$("$pdem" "$@" 2>&1 >/dev/null)
  local code=$?
  if [ "$code" -ne 2 ] || ! grep -q -- "$words" <<<"$err"; then
    echo "FAIL: pdem $* -> exit $code, message: $err (expected exit 2 mentioning '$words')"
    failures=$((failures + 1))
  fi
}

expect_refusal "--v0" collide --v0 -1
expect_refusal "--v0" collide --v0 0
expect_refusal "contact.gamma_n" collide --v0 1 --set contact.gamma_n=-5
expect_refusal "contact.clamp" collide --v0 1 --set contact.clamp=3
expect_refusal "unknown scene key 'contact.gama_n'" collide --v0 1 --set contact.gama_n=5
expect_refusal "section.key=value" collide --v0 1 --set gamma_n
expect_refusal "--angle" collide --v0 1 --angle 95
expect_refusal "excludes" collide --v0 1 --angle 30 --vt 1
scene=$(mktemp --suffix=.toml)
trap 'rm -f "$scene"' EXIT
printf '[grains]\ncount = 0\n' >"$scene"
expect_refusal "--plot needs --out" trace "$scene" --f 15 --cycles 1 --plot
expect_refusal "--plot needs --out" sweep "$scene" --f 15 --plot

json=$("$pdem" collide --v0 1 --vt 0.5 --wall --json)
for field in e_n e_t w_out t_contact a_max E_coll E_fric ledger_residual steps dt; do
  if ! grep -q "\"$field\"" <<<"$json"; then
    echo "FAIL: collide --json lacks field $field"
    failures=$((failures + 1))
  fi
done
passed=$((10 + 10 - failures))
echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
