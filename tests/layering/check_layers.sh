#!/usr/bin/env bash
# Fails when code below the renderer includes graphics or window headers:
# src/core is data, formats and scale logic only (docs/ARCHITECTURE.md).
# (The build enforces the same with the poison headers of cmake/poison, and
# the configure with a check of the core libraries' links; this test also
# covers apps/cli and names every offending line at once.)
set -u
root=${1:?project root}
bad=$(grep -rnE '#\s*include\s*[<"](GL/|GLES|EGL/|epoxy/|GLFW/|imgui|glad)' "$root/src/core" "$root/apps/cli" 2>/dev/null || true)
if [ -n "$bad" ]; then
  echo "graphics headers outside src/render and apps/viewer:"
  echo "$bad"
  exit 1
fi
echo "layering ok: src/core and apps/cli include no GL, EGL or window headers"
# The renderer draws frames: it may include the frame layer and the plain
# model and scale types it carries, never the molecule module, plans or I/O.
bad=$(grep -rnE '#\s*include\s*"core/' "$root/src/render" | grep -vE '"core/(frame|model|scale/semantic)[^"]*"' || true)
if [ -n "$bad" ]; then
  echo "src/render includes core code other than core/frame and the model types:"
  echo "$bad"
  exit 1
fi
echo "layering ok: src/render includes only core/frame and the model types"
