#!/usr/bin/env bash
# Resident memory of the viewer over a long scripted replay (issue 10: a
# ten-minute replay of motion, clicks and zooms ends within 5% of where it
# was after the first minute). The replay repeats one cycle (zoom in to the
# atoms and out, orbit, pan, clicks, level keys, and a search of each of
# eight places with the nucleosomes and chromosome-with-detail levels
# there) for MINUTES minutes;
# memory is marked after the first minute of cycles and checked at the end.
# Every cycle visits all eight places, so what the frame cache holds for
# them is made in the first minute: a growth after it is not the cache
# filling with places seen for the first time.
# Usage: bench/viewer_memory.sh [BIN] [MINUTES] [GENOME OPTIONS...]
set -euo pipefail
bin=${1:-./build/release/scaletrotter}; minutes=${2:-10}; shift 2 || shift $# || true
out=${OUT:-$(mktemp -d)}; mkdir -p "$out"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
. "$(dirname "$0")/../scripts/xvfb.sh"
start_xvfb
cycle() {
  echo "key 0"; echo "wait-idle"
  echo "click 640 360"; echo "wait-idle"
  for _ in 1 2 3 4 5 6 7; do echo "wheel 10"; done
  echo "drag left 500 360 800 400 20"; echo "wait-idle"
  echo "click 640 360"; echo "wait-idle"
  for _ in 1 2 3 4; do echo "wheel -10"; done
  echo "drag right 640 360 700 300 15"; echo "wait-idle"
  for place in "${places[@]}"; do echo "search $place"; echo "key 4"; echo "wait-idle"; echo "key 2"; echo "wait-idle"; done
  echo "drag left 300 300 900 500 30"; echo "key home"; echo "wait-idle"
}
# One cycle first, timed, to know how many make the replay.
places=(TP53 EGFR chr7:55,000,000 chr1#1:100,000,000 MYC chr9 BRCA1 chrX:20Mb)
cycle > "$out/one.txt"
start=$(date +%s.%N)
"$bin" view "$@" --size 1280x720 --script "$out/one.txt" >"$out/one.log" 2>&1
one=$(echo "$(date +%s.%N) - $start" | bc)
cycles=$(echo "($minutes * 60) / $one + 1" | bc)
first=$(echo "60 / $one + 1" | bc)
echo "one cycle: ${one} s (with start-up); $cycles cycles, memory marked after $first"
{
  for i in $(seq "$cycles"); do
    cycle
    echo "log-memory"
    [ "$i" = "$first" ] && echo "mark-memory"
  done
  echo "expect memory-within 5%"
} >"$out/long.txt"
start=$(date +%s)
/usr/bin/time -v "$bin" view "$@" --size 1280x720 --script "$out/long.txt" >"$out/long.log" 2>&1 && status=0 || status=$?
echo "replay: $(( $(date +%s) - start )) s, exit $status"
grep -E "resident memory|expect memory|memory-within|Maximum resident" "$out/long.log" || true
exit $status
