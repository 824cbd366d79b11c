#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build
# the release, show the built-in human genome (generated once, then loaded
# from the cache) and open the interactive viewer on it when there is a
# display; without one, render a still of the nucleus and a tour that zooms
# from the whole nucleus through chr7 down to the atoms of its DNA.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
st=./build/release/scaletrotter
$st info
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${ST_NO_VIEWER:-}" ]; then
  echo "opening the viewer (F1 in the window lists the controls; ST_NO_VIEWER=1 renders the still and the tour instead)"
  exec $st view --focus chr7
fi
mkdir -p output
$st render --scale nucleus --size 1920x1080 -o output/nucleus.png
$st tour --from nucleus --to atoms --focus chr7 --seconds 16 --fps 24 --size 1280x720 -o output/tour.mp4
echo
echo "still: $(pwd)/output/nucleus.png"
echo "tour:  $(pwd)/output/tour.mp4"
echo "no display here: on a desktop, $st view opens the interactive viewer"
