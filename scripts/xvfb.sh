# Sourced by the viewer's test and benchmarks: start_xvfb starts a virtual
# display of its own (1280x720x24) on a free-looking number, waits for its
# socket, exports DISPLAY and stops it when the calling script exits.
start_xvfb() {
  command -v Xvfb >/dev/null || { echo "Xvfb is not installed (scripts/install-deps.sh installs it)" >&2; return 1; }
  local n=$(( 90 + RANDOM % 800 ))
  Xvfb ":$n" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
  ST_XVFB_PID=$!
  trap 'kill $ST_XVFB_PID 2>/dev/null' EXIT
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
  export DISPLAY=":$n"
}
