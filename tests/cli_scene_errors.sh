#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Malformed scene files and overrides: each is refused with exit code 2, a
# message naming the key (or the problem), and no output written.
set -u
pdem=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0

check() {  # check WORDS SCENE_TEXT [EXTRA ARGS...]
  local words=$1 text=$2
  shift 2
  cases=$((cases + 1))
  printf '%s\n' "$text" > "$work/scene.toml"
  local err code
  err=$("$pdem" run "$work/scene.toml" --set grains.count=0 --set run.max_cycles=2 --out "$work/out" "$@" 2>&1 >/dev/null)
  code=$?
  if [ "$code" -ne 2 ] || ! grep -qF -- "$words" <<<"$err"; then
    echo "FAIL [$text $*]: exit $code, message: $err (expected exit 2 naming '$words')"
    failures=$((failures + 1))
  elif [ -e "$work/out" ]; then
    echo "FAIL [$text $*]: output written despite the error"
    failures=$((failures + 1))
  fi
}

check "grains.count" $'[grains]\ncount = -3'
check "grains.count" $'[grains]\ncount = 2.5'
check "grains.count" $'[grains]\ncount = "many"'
check "grains.diameter" $'[grains]\ndiameter = 0'
check "grains.diameter" $'[grains]\ndiameter = 0.05'
check "grains.mass" $'[grains]\nmass = -1e-3'
check "grains.mass and grains.density" $'[grains]\nmass = 1e-3\ndensity = 7800'
check "grains.total_mass" $'[grains]\ntotal_mass = 0'
check "grains.total_mass = 0.227 kg and grains.count = 1" $'[grains]\ntotal_mass = 0.227' --set grains.count=1
check "contact.kn" $'[contact]\nkn = 0'
check "contact.kn and contact.young" $'[contact]\nkn = 4e9\nyoung = 2e11'
check "contact.poisson" $'[contact]\npoisson = 0.7'
check "contact.kn_scaling" $'[contact]\nkn_scaling = "linear"'
check "contact.gamma_n" $'[contact]\ngamma_n = -1'
check "contact.gamma_t" $'[contact]\ngamma_t = "high"'
check "contact.mu" $'[contact]\nmu = -0.3'
check "contact.clamp" $'[contact]\nclamp = 1'
check "contact.onset_correction" $'[contact]\nonset_correction = "yes"'
check "contact.torque_arm" $'[contact]\ntorque_arm = "lever"'
check "enclosure.mass" $'[enclosure]\nmass = 0'
check "enclosure.height" $'[enclosure]\nheight = -0.1'
check "enclosure.spring" $'[enclosure]\nspring = "stiff"'
check "drive.mode" $'[drive]\nmode = "shaker"'
check "drive.frequency" $'[drive]\nfrequency = -15'
check "drive.amplitude" $'[drive]\namplitude = -0.001'
check "world.gravity" $'[world]\ngravity = -9.81'
check "run.dt" $'[run]\ndt = "fast"'
check "run.tolerance" $'[run]\ntolerance = 0'
check "run.block_cycles" $'[run]\nblock_cycles = 0'
check "unknown scene key 'grains.colour'" $'[grains]\ncolour = "red"'
check "unknown scene key 'damper.mass'" $'[damper]\nmass = 1'
check "must be a section" $'count = 250'
check "line 2" $'[grains]\ncount = = 3'
check "run.ledger" '' --set run.ledger=maybe
check "unknown scene key 'grain.count'" '' --set grain.count=3
check "section.key=value" '' --set grains.count

echo "$((cases - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
