#!/usr/bin/env bash
# Approves new golden images: copies the images a GL test run wrote (actual
# renders of failing or missing goldens) into tests/golden/. Look at each one
# first; say in the commit message why the picture changed.
#   scripts/approve-goldens.sh [OUTPUT_FOLDER]   (default build/ci/golden-out)
# To renew every golden after an intended change of the pictures:
#   ST_GOLDEN_KEEP=1 ctest --preset ci -L gl; scripts/approve-goldens.sh
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-build/ci/golden-out}
shopt -s nullglob
n=0
for f in "$src"/*.png; do
  case "$f" in *.diff.png) continue ;; esac
  cp "$f" tests/golden/
  echo "approved tests/golden/$(basename "$f")"
  n=$((n+1))
done
[ "$n" -gt 0 ] || echo "nothing to approve in $src (run: ctest --preset ci -L gl)"
