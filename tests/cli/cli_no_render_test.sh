#!/usr/bin/env bash
# The command line built without the renderer (-DST_RENDER=OFF, the
# no-render preset): render and tour are there and say the build has none
# (status 1); what needs no GL still works.
set -u
bin=${1:?usage: cli_no_render_test.sh SCALETROTTER}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME=$tmp/cache
. "$(dirname "$0")/lib.sh"

check help 0 "$bin" --help
expect_text help-says "$tmp/out" "not in this build"
check render 1 "$bin" render --preset mini --scale 3 -o "$tmp/x.png"
expect_text render-msg "$tmp/err" "this build of scaletrotter has no renderer"
check tour 1 "$bin" tour --preset mini -o "$tmp/x.mp4"
expect_text tour-msg "$tmp/err" "-DST_RENDER=OFF"
check frame 0 "$bin" frame --preset mini --scale 3 --json
cp "$tmp/out" "$tmp/frame.json"
check frame-json 0 jq -e '.layers | length > 0' "$tmp/frame.json"
check plan 0 "$bin" plan --preset mini --scale 5 --json
check info 0 "$bin" info --preset mini
echo "cli without the renderer: $pass passed, $fail failed"
[ "$fail" = 0 ]
