#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build
# the release, and show the built-in human genome (generated once, then
# loaded from the cache).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
./build/release/scaletrotter info "$@"
