#!/usr/bin/env bash
# The viewer's frame rate while the camera moves, at every level, in a real
# window under Xvfb (started here): at each level a 40-step orbit drag, then
# the time from the last input (the drag let go) to the end of the first
# full-quality frame (the last motion frame, where those are full quality),
# and to the end of the last frame drawn (the highlight of what is under
# the cursor, picked again in the full frame, may differ).
# Usage: bench/viewer_fps.sh [BIN] [GENOME OPTIONS...]   (default: the
# release build on the built-in genome). Prints a table; the raw frame
# times stay in $OUT (default: a temporary folder).
set -euo pipefail
bin=${1:-./build/release/scaletrotter}; shift || true
out=${OUT:-$(mktemp -d)}; mkdir -p "$out"
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
. "$(dirname "$0")/../scripts/xvfb.sh"
start_xvfb
script=$out/fps.txt
points="0 1 2 3 4 5 6 7"
[ "${TRANSITIONS:-1}" = 0 ] || points="$points 0.5 1.5 2.5 3.5 4.5 5.5 6.5"
{
  echo "wait-idle"
  for level in $points; do
    echo "key ${level%.5}"; echo "wait-idle"
    [ "$level" != "${level%.5}" ] && { echo "wheel 5"; echo "wait-idle"; }
    echo "mark"
    echo "drag left 400 360 880 360 40"
    echo "wait-idle"; echo "frame-times $out/level_$level.json"
  done
} >"$script"
"$bin" view "$@" --focus chr7 --size 1280x720 --script "$script" >"$out/log.txt" 2>&1
printf "| level | motion frames | median draw (ms) | median interval (ms) | frames/s | motion resolution | last input -> full frame (ms) | -> last frame (ms) |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n"
for level in $points; do
  jq -r --arg l "$level" '
    ([.[] | select(.motion // (.full | not))] ) as $m |
    ($m | map(.ms) | sort) as $t |
    (if ($t | length) > 0 then $t[(($t | length) / 2 | floor)] else 0 end) as $med |
    ([range(1; $m | length) as $i | $m[$i].at_s - $m[$i - 1].at_s] | sort) as $d |
    (if ($d | length) > 0 then $d[(($d | length) / 2 | floor)] * 1000 else 0 end) as $gap |
    (. as $all | ([range(0; length) | select($all[.].motion // ($all[.].full | not))] | last) as $lm | $all[(($lm // -1) + 1):]) as $after |
    (($after | first) // (if ($m | last | .full) then ($m | last) else null end)) as $f |
    (($after | last) // $f) as $z |
    "| \($l) | \($m | length) | \($med | . * 10 | round / 10) | \($gap | . * 10 | round / 10) | \(if $gap > 0 then (1000 / $gap | . * 10 | round / 10) else "-" end) | \(if ($m | length) > 0 then "\($m | last | .width)x\($m | last | .height)" else "-" end) | \(if $f then ($f.since_input_s * 1000 | round) else "-" end) | \(if $f then (($z.at_s - $f.at_s + $f.since_input_s) * 1000 | round) else "-" end) |"
  ' "$out/level_$level.json"
done
echo "raw frame times: $out"
