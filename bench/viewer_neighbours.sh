#!/usr/bin/env bash
# The window while the first neighbours query at the nucleosome level waits
# for its spatial index (about 1.5 s to build on the built-in genome): a
# click with the neighbours tool, then at once a 40-step orbit drag, in a
# real window under Xvfb. Prints the longest and the median interval between
# frames from the click to the end, and the number of neighbours found.
# Usage: bench/viewer_neighbours.sh [BIN]   (default: the release build)
set -euo pipefail
bin=${1:-./build/release/scaletrotter}
out=${OUT:-$(mktemp -d)}; mkdir -p "$out"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
. "$(dirname "$0")/../scripts/xvfb.sh"
start_xvfb
cat >"$out/script.txt" <<'SCRIPT'
wait-idle
key 4
wait-idle
tool neighbours
mark
click 640 360
drag left 400 360 880 360 40
wait-idle
frame-times FRAMES
expect neighbours > 0
quit
SCRIPT
sed -i "s|FRAMES|$out/frames.json|" "$out/script.txt"
"$bin" view --focus chr7 --size 1280x720 --script "$out/script.txt" >"$out/log.txt" 2>&1
jq -r '
  ([range(1; length) as $i | .[$i].at_s - .[$i - 1].at_s] | sort) as $d |
  "frames \(length), longest interval \($d | last * 1000 | round) ms, median \($d[(($d | length) / 2 | floor)] * 1000 | round) ms"
' "$out/frames.json"
grep -o "[0-9]* nucleosome within [0-9]* nm[^\"]*" "$out/log.txt" | tail -1 || true
