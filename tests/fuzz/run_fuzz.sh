#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs fuzz_scene for a bounded time; fails on any finding.
#   run_fuzz.sh FUZZ_SCENE [SECONDS [ARTIFACT_DIR]]
# First replays tests/fuzz/findings/ (reproducers of earlier findings: each
# must pass once its defect is fixed), then fuzzes from tests/fuzz/corpus/ with
# tests/fuzz/scene.dict. New inputs go to a temporary directory: the committed
# corpus is left as it is. A finding's reproducer (crash-*, leak-*, timeout-*,
# oom-*) stays in ARTIFACT_DIR; copy it to tests/fuzz/findings/.
set -u
fuzzer=$1
seconds=${2:-60}
artifacts=${3:-$PWD/fuzz_scene-artifacts}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$artifacts"
rm -f "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/slow-unit-*
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
limits=(-timeout=5 -rss_limit_mb=2048 -max_len=8192)
failed=0

mapfile -t known < <(find "$here/findings" -type f ! -name '*.md' | sort)
if [ ${#known[@]} -gt 0 ]; then
  echo "run_fuzz: replaying ${#known[@]} earlier findings"
  for f in "${known[@]}"; do
    if ! "$fuzzer" "${limits[@]}" "$f" >"$work/replay.log" 2>&1; then
      echo "run_fuzz: FAIL: earlier finding ${f#"$here"/} still fails:"
      grep -E 'ERROR|runtime error|SUMMARY|fuzz_scene:|terminate|what\(\)|#[0-9]+ ' "$work/replay.log" | head -25
      failed=1
    fi
  done
fi

mkdir -p "$work/corpus"
echo "run_fuzz: fuzzing for ${seconds} s"
"$fuzzer" "${limits[@]}" -max_total_time="$seconds" -print_final_stats=1 -dict="$here/scene.dict" \
  -artifact_prefix="$artifacts/" "$work/corpus" "$here/corpus" >"$work/fuzz.log" 2>&1
status=$?
grep -E '^#[0-9]+.*(INITED|DONE)|^stat::number_of_executed_units|^Done ' "$work/fuzz.log"
found=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \))
if [ "$status" -ne 0 ] || [ -n "$found" ]; then
  echo "run_fuzz: FAIL: fuzz_scene exited with $status; the report:"
  grep -v -E '^#[0-9]+ +(NEW|REDUCE|pulse)|^	NEW_FUNC' "$work/fuzz.log" | tail -60
  for f in $found; do
    echo "run_fuzz: reproducer $f (rerun: $fuzzer $f):"
    od -c "$f" | head -20
  done
  failed=1
fi
[ "$failed" -eq 0 ] && echo "run_fuzz: no findings"
exit "$failed"
