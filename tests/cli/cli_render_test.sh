#!/usr/bin/env bash
# plan / render / tour from the command line (label gl: needs EGL).
set -u
bin=${ST_BIN:?}; structures=${ST_STRUCTURES:?}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
. "$(dirname "$0")/lib.sh"

check plan-json 0 "$bin" plan --preset mini --scale 2.5 --focus chr7 --json
expect_eq plan-level "$(jq -r .level "$tmp/out")" chromosome-detail
expect_eq plan-layers "$(jq '.layers | length' "$tmp/out")" 2
expect_eq plan-mask "$(jq '.layers[1].mask_layer' "$tmp/out")" 0
check plan-by-name 0 "$bin" plan --preset mini --scale fibers --json
expect_eq plan-name-scale "$(jq .scale "$tmp/out")" 3
check bad-scale 2 "$bin" plan --preset mini --scale 9
check bad-level 2 "$bin" plan --preset mini --scale cells
check bad-param 2 "$bin" plan --preset mini --fade-in-begin 0.9
check bad-focus 1 "$bin" plan --preset mini --focus chrZ
check bad-size 2 "$bin" render --preset mini --size 10x10 -o "$tmp/x.png"
check render 0 "$bin" render --preset mini --scale chromosome --size 320x180 -o "$tmp/still.png"
expect_eq png-magic "$(head -c 4 "$tmp/still.png" | tail -c 3)" PNG
# An imported cell with the shared import options, as info takes them.
check render-cell 0 "$bin" render "$structures/gm12878_cell1_chr1-9.3dg" --nm-per-unit 1000 --assembly hg19 --scale chromosome --size 160x90 -o "$tmp/cell.png"
expect_eq render-cell-scale "$(grep -c '1000 nm per unit, as given' "$tmp/err")" 1
expect_eq render-cell-png "$(head -c 4 "$tmp/cell.png" | tail -c 3)" PNG
check tour-png 0 "$bin" tour --preset mini --seconds 0.3 --fps 10 --size 160x90 -o "$tmp/frames"
expect_eq frames "$(ls "$tmp/frames" | wc -l)" 3
# A camera path (the viewer's keyframes) instead of --from/--to; the last
# frame is the last keyframe's still.
cat >"$tmp/path.json" <<'JSON'
{"keyframes": [{"scale": 0, "focus": "chr7"}, {"scale": 2, "azimuth": 40, "focus": "chr7", "seconds": 1},
               {"scale": 3, "azimuth": 40, "focus": "chr9#1:300000", "seconds": 1}]}
JSON
check tour-path 0 "$bin" tour --preset mini --path "$tmp/path.json" --seconds 0.5 --fps 10 --size 160x90 -o "$tmp/pframes"
expect_eq path-frames "$(ls "$tmp/pframes" | wc -l)" 5
check path-last-still 0 "$bin" render --preset mini --scale 3 --azimuth 40 --focus chr9#1:300000 --size 160x90 -o "$tmp/last.png"
expect_eq path-ends-at-last-key "$(cmp -s "$tmp/last.png" "$tmp/pframes/frame_00004.png"; echo $?)" 0
echo '{"keyframes": [{"scale": 0, "focus": "chrZ"}]}' >"$tmp/badpath.json"
check tour-bad-path 1 "$bin" tour --preset mini --path "$tmp/badpath.json" --seconds 0.2 --fps 10 --size 160x90 -o "$tmp/bf"
expect_eq bad-path-msg "$(grep -c 'keyframe 1' "$tmp/err")" 1
check tour-path-and-from 2 "$bin" tour --preset mini --path "$tmp/path.json" --from 2 -o "$tmp/x"
if command -v ffmpeg >/dev/null; then
  check tour-mp4 0 "$bin" tour --preset mini --seconds 0.5 --fps 10 --size 160x90 -o "$tmp/t.mp4"
  expect_eq mp4-frames "$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/t.mp4")" 5
  check odd-size 2 "$bin" tour --preset mini --size 161x90 -o "$tmp/t2.mp4"
fi
# Frame times for anyone's machine: --repeat N (text, or --json for scripts).
check repeat-json 0 "$bin" render --preset mini --scale chromosome --size 160x90 --repeat 3 --json
expect_eq repeat-frames "$(jq '.frames' "$tmp/out")" 3
expect_eq repeat-order "$(jq '.min_ms <= .median_ms and .median_ms <= .max_ms and .min_ms > 0' "$tmp/out")" true
expect_eq repeat-shares "$(jq '[.passes[].share] | add | . > 0.99 and . < 1.01' "$tmp/out")" true
expect_eq repeat-fragments "$(jq '.sphere_passes.fragments > 0 and .sphere_passes.primitives > 0' "$tmp/out")" true
check repeat-text 0 "$bin" render --preset mini --scale 0 --size 160x90 --repeat 2
expect_text repeat-text-median "$tmp/out" "median"
check repeat-json-needs-repeat 2 "$bin" render --preset mini --size 160x90 --json -o "$tmp/x.png"
check render-needs-output 2 "$bin" render --preset mini --size 160x90

# A structure's generated detail renders at every level with content, with a
# caption saying so; with --no-generate a level without data is an error.
for s in 2 3 4 5 6 7; do
  check "render-cell-level-$s" 0 "$bin" render "$structures/gm12878_cell1_chr1-9.3dg" --scale $s --size 160x90 -o "$tmp/cell$s.png"
  if grep -qE "wrote .* [1-9][0-9]* spheres\)" "$tmp/err"; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL render-cell-level-$s: nothing drawn"; cat "$tmp/err"; fi
done
check render-cell-no-generate 1 "$bin" render "$structures/gm12878_cell1_chr1-9.3dg" --scale 2 --no-generate --size 160x90 -o "$tmp/blank.png"
if grep -qF "scale 2.00 (chromosome-detail) cannot be drawn: this genome's finest level is locus" "$tmp/err" && [ ! -e "$tmp/blank.png" ]; then
  pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL render-cell-no-generate-msg:"; cat "$tmp/err"; fi

echo "cli render: $pass passed, $fail failed"
[ "$fail" = 0 ]
