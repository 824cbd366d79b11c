#!/usr/bin/env bash
# The whole test suite: a build with warnings as errors and its tests, the
# same under AddressSanitizer + UndefinedBehaviorSanitizer, and a short
# libFuzzer run of each reader (GSS, .3dg, native, template and the bead
# formats: .ndb, N3D, .nucle3d, .sw, .g3d, .cmm, PDB beads). FUZZ_SECONDS
# (default 15) per target. The browser build (scripts/web.sh) and its page
# test in headless Chromium (tests/web/web_test.mjs) run after the first
# build; the command line built without the renderer before the fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

echo "== build and test (warnings are errors)"
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"

echo "== the browser build and its test (headless Chromium, SwiftShader WebGL 2)"
bash scripts/web.sh --build
node --experimental-websocket tests/web/web_test.mjs

echo "== build and test under ASan + UBSan"
cmake --preset ci-asan >/dev/null
cmake --build --preset ci-asan -j "$jobs"
ctest --preset ci-asan -j "$jobs" -LE gl   # GL tests run in the first build: Mesa under ASan is slow and leaks by design

echo "== the command line without the renderer (-DST_RENDER=OFF)"
cmake --preset no-render >/dev/null
cmake --build --preset no-render -j "$jobs"
bash tests/cli/cli_no_render_test.sh build/no-render/scaletrotter

echo "== fuzz the readers"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs"
bash fuzz/run.sh "${FUZZ_SECONDS:-15}"
echo "all tests passed"
