#!/usr/bin/env bash
# The browser build: compiles the page with Debian's emscripten into
# build/web/ (index.html, app.js, gen_worker.js, scaletrotter.js, scaletrotter.wasm), then
# serves that folder on 127.0.0.1 and prints the URL. Any static host can
# serve the same files.
#   bash scripts/web.sh            build and serve on port 8080 (ST_WEB_PORT)
#   bash scripts/web.sh --build    build only
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v emcc >/dev/null; then
  bash scripts/install-deps.sh
fi
export NODE_PATH=/usr/share/nodejs  # Debian's emscripten finds its node modules there
emcmake cmake -S . -B build/web-cmake -G Ninja -DCMAKE_BUILD_TYPE=Release -DST_WEB_SITE="$PWD/build/web" >/dev/null
cmake --build build/web-cmake
raw=$(cat build/web/index.html build/web/app.js build/web/gen_worker.js build/web/scaletrotter.js build/web/scaletrotter.wasm | wc -c)
gz=$(cat build/web/index.html build/web/app.js build/web/gen_worker.js build/web/scaletrotter.js build/web/scaletrotter.wasm | gzip -9 | wc -c)
echo "page: build/web/ ($((raw / 1024)) KiB, $((gz / 1024)) KiB gzip-compressed)"
[ "${1:-}" = "--build" ] && exit 0
port=${ST_WEB_PORT:-8080}
echo "ScaleTrotter in the browser: http://127.0.0.1:$port/   (Ctrl-C stops the server)"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory build/web
