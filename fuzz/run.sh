#!/usr/bin/env bash
# Runs each fuzz target for N seconds (default 60) from the test fixtures:
#   fuzz/run.sh [seconds] [target...]      targets: gss 3dg native template ndb n3d nucle3d sw g3d cmm bead_pdb view_sets
# Build first: cmake --preset fuzz && cmake --build --preset fuzz
# RUNS=n runs n inputs per target instead of a time limit (the campaign in
# docs/BENCHMARKS.md); CORPUS_DIR=dir keeps each target's corpus in dir/<target>.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(gss 3dg native template ndb n3d nucle3d sw g3d cmm bead_pdb view_sets)
bin=build/fuzz/fuzz
for t in "${targets[@]}"; do
  case $t in
    gss) seeds=(tests/data/gss tests/data/malformed); max_len=8192 ;;
    3dg) seeds=(tests/data/3dg tests/data/malformed); max_len=8192 ;;
    native) seeds=(tests/data/native tests/data/malformed); max_len=8192 ;;
    template) seeds=(tests/data/pdb); max_len=8192 ;;
    ndb|n3d|nucle3d|sw) seeds=(tests/data/$t tests/data/malformed); max_len=8192 ;;
    g3d) seeds=(tests/data/g3d tests/data/malformed); max_len=16384 ;;
    cmm) seeds=(tests/data/cmm tests/data/malformed); max_len=8192 ;;
    bead_pdb) seeds=(tests/data/bead_pdb tests/data/malformed); max_len=8192 ;;
    view_sets) seeds=(tests/data/view_sets); max_len=16384 ;;
    *) echo "unknown fuzz target $t"; exit 2 ;;
  esac
  if [ -n "${CORPUS_DIR:-}" ]; then work=$CORPUS_DIR/$t; mkdir -p "$work"; else work=$(mktemp -d); fi
  if [ -n "${RUNS:-}" ]; then limit=(-runs="$RUNS"); echo "fuzz_$t for $RUNS inputs"
  else limit=(-max_total_time="$secs"); echo "fuzz_$t for ${secs}s"; fi
  status=0
  log=$(mktemp)
  "$bin/fuzz_$t" "${limit[@]}" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 "$work" "${seeds[@]}" >"$log" 2>&1 || status=$?
  grep -E "^(stat::|==[0-9]+==|SUMMARY|artifact_prefix|Test unit written|Done)" "$log" || true
  if [ "$status" -ne 0 ]; then tail -40 "$log"; echo "fuzz_$t failed"; exit 1; fi
  rm -f "$log"
  [ -n "${CORPUS_DIR:-}" ] || rm -rf "$work"
done
