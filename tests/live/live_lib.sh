# What the live window's tests share (sourced by check_live_view.sh and check_lab_view.sh,
# inside Xvfb, from the work folder): start the viewer with --echo into echo.log, wait for
# the lines it prints, press keys, save, and end it with Ctrl+Q.

fail() { echo "FAIL: $*"; echo "--- viewer output:"; cat echo.log 2>/dev/null; exit 1; }

# start_viewer TESSERA ARGS...: `tessera view ARGS --echo` in the background; sets $viewer and
# $win once the window's controls are printed. Under ASan the viewer runs without
# LeakSanitizer: at exit, SDL's D-Bus connection and Mesa hold blocks by design, and their
# stacks (libraries without frame pointers) cannot be told apart for a suppression. Every
# other ASan and UBSan check stays on, and the render thread's code is leak-checked by the
# unit tests (RenderWorker.*).
start_viewer() {
  local tessera=$1
  shift
  ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "$tessera" view "$@" --echo >echo.log 2>&1 &
  viewer=$!
  trap 'kill $viewer 2>/dev/null || true' EXIT
  await '^control ' >/dev/null
  win=$(xdotool search --sync --name '^Tessera$' | head -1)
}

count() { grep -E -c "$1" echo.log || true; }

# Waits (up to 60 s) until the viewer has printed a line matching $1; prints the last match.
await() {
  for _ in $(seq 600); do
    if grep -E -q "$1" echo.log; then grep -E "$1" echo.log | tail -1; return 0; fi
    kill -0 $viewer 2>/dev/null || fail "the viewer exited while waiting for '$1'"
    sleep 0.1
  done
  fail "no line matching '$1' within 60 s"
}

# Waits (up to 60 s) until more than $2 lines match $1: a line printed after some input.
await_more() {
  for _ in $(seq 600); do
    [[ $(count "$1") -gt $2 ]] && return 0
    kill -0 $viewer 2>/dev/null || fail "the viewer exited while waiting for '$1'"
    sleep 0.1
  done
  fail "no new line matching '$1' within 60 s"
}

# press KEY [save]: the key, then (with a second argument) wait for the save it causes.
press() {
  local before; before=$(count '^saved ')
  xdotool key --window "$win" "$1"
  [[ -z ${2:-} ]] && return 0
  await_more '^saved ' "$before"
}

# Ctrl+Q must end the viewer with status 0 (under ASan, with every check but leaks on). The
# window may be gone before xdotool sends the key releases: its BadWindow is expected.
quit_viewer() {
  xdotool key --window "$win" ctrl+q 2>/dev/null || true
  for _ in $(seq 300); do kill -0 $viewer 2>/dev/null || break; sleep 0.1; done
  kill -0 $viewer 2>/dev/null && fail "Ctrl+Q: the viewer is still running"
  local status=0
  wait $viewer || status=$?
  [[ $status -eq 0 ]] || fail "the viewer exited with status $status"
}
