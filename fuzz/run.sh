#!/usr/bin/env bash
# Runs each fuzz target for N seconds (default 60) from the test fixtures.
# Build first: cmake --preset fuzz && cmake --build --preset fuzz
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
bin=build/fuzz/fuzz
for t in gss 3dg; do
  work=$(mktemp -d)
  seeds=(tests/data/malformed)
  [ "$t" = gss ] && seeds+=(tests/data/gss) || seeds+=(tests/data/3dg)
  echo "fuzz_$t for ${secs}s"
  status=0
  "$bin/fuzz_$t" -max_total_time="$secs" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 "$work" "${seeds[@]}" >"$work.log" 2>&1 || status=$?
  grep -E "^(stat::number_of_executed_units|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written)" "$work.log" || true
  if [ "$status" -ne 0 ]; then tail -40 "$work.log"; echo "fuzz_$t failed"; exit 1; fi
  rm -f "$work.log"
  rm -rf "$work"
done
