#!/usr/bin/env bash
# Scripted replays of the viewer in a real window: Xvfb is started here (a
# display of its own), `scaletrotter view --script` replays each script and
# fails on the first expectation that does not hold.
set -u
bin=${ST_BIN:?}; diff=${ST_IMAGE_DIFF:?}; here=$(cd "$(dirname "$0")" && pwd); golden=${ST_GOLDEN:?}
out=${ST_GOLDEN_OUT:-$(mktemp -d)}; mkdir -p "$out"
tmp=$(mktemp -d)
export XDG_CACHE_HOME=$tmp/cache LP_NUM_THREADS=${LP_NUM_THREADS:-2}
. "$here/../../scripts/xvfb.sh"
start_xvfb || exit 1
trap 'kill $ST_XVFB_PID 2>/dev/null; rm -rf "$tmp"' EXIT
pass=0; fail=0
replay() {  # name script genome-options...
  local name=$1 script=$2; shift 2
  sed -e "s|@BAD@|$here/../data/malformed/wrong_count.gss|" -e "s|@DATA@|$here/../data|" -e "s|@OUT@|$out|" "$here/$script" >"$tmp/$script"
  if "$bin" view "$@" --size 1280x720 --script "$tmp/$script" >"$tmp/$name.log" 2>&1; then
    pass=$((pass+1))
  else
    fail=$((fail+1)); echo "FAIL $name:"; tail -15 "$tmp/$name.log"
  fi
}
replay zoom_to_atoms zoom_to_atoms.txt --preset mini
replay click_chromosome click_chromosome.txt --preset coarse
replay search_tp53 search_tp53.txt --preset coarse
replay bad_file bad_file.txt --preset coarse
replay screenshot screenshot.txt --preset coarse
replay measure measure.txt --preset mini
replay neighbours neighbours.txt --preset mini
replay track track.txt --preset mini --track cpg
replay distance_map distance_map.txt --preset mini
cell=$here/../../data/structures/gm12878_cell1_chr1-9.3dg
replay own_structure own_structure.txt "$cell"
replay no_generate no_generate.txt "$cell" --no-generate
# The screenshot against its golden: the same renderer as the GL goldens,
# so the same small tolerance (llvmpipe rounding at sphere rims).
if [ -f "$out/viewer_chromosome.png" ] && "$diff" "$out/viewer_chromosome.png" "$golden/viewer_chromosome.png" 1.0 200; then
  pass=$((pass+1))
else
  fail=$((fail+1)); echo "FAIL screenshot golden: $out/viewer_chromosome.png against $golden/viewer_chromosome.png"
fi
# Without a display the viewer says so and fails cleanly.
if DISPLAY= "$bin" view --preset mini >"$tmp/nodisplay.log" 2>&1; then
  fail=$((fail+1)); echo "FAIL no-display: exit 0"
elif grep -q "no display" "$tmp/nodisplay.log"; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL no-display:"; cat "$tmp/nodisplay.log"; fi
echo "viewer: $pass passed, $fail failed"
[ "$fail" = 0 ]
