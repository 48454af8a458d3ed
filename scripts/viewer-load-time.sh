#!/usr/bin/env bash
# How long the stage viewer takes to open and show a pixel's values, in headless Chromium:
# the 1280x720 Cornell box page (tessera render --viewer) opened with #click=640,360. Two
# figures, RUNS times each, medians: the page's own time from the start of navigation to the
# values of that pixel on screen (performance.now() when they are shown, which the page
# records), and the wall time of the whole browser run against that of an empty page (the
# browser's start and exit).
#   scripts/viewer-load-time.sh [RUNS]     (after scripts/test.sh or a release build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-5}
tessera=$root/build/release/engine/tessera
chromium=$(command -v chromium || command -v chromium-browser)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$tessera" render cornell --width 1280 --height 720 --viewer --quiet --out "$dir/page"
echo '<!doctype html><html><body><pre id="values">empty</pre></body></html>' >"$dir/empty.html"
open_page() {  # URL -> seconds, and the DOM in $dir/dom.html
  local t0 t1
  t0=$(date +%s.%N)
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking --virtual-time-budget=10000 \
    --user-data-dir="$dir/profile" --dump-dom "$1" >"$dir/dom.html" 2>/dev/null
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f\n", b - a }'
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
page=() empty=() shown=()
for _ in $(seq "$runs"); do
  page+=("$(open_page "file://$dir/page/index.html#click=640,360")")
  grep -q 'pixel (640, 360)' "$dir/dom.html" || { echo "the page did not show pixel (640, 360)" >&2; exit 1; }
  shown+=("$(sed -n 's/.*data-shown-at="\([0-9]*\)".*/\1/p' "$dir/dom.html")")
  empty+=("$(open_page "file://$dir/empty.html")")
done
size=$(stat -c %s "$dir/page/index.html")
p=$(printf '%s\n' "${page[@]}" | median) e=$(printf '%s\n' "${empty[@]}" | median) v=$(printf '%s\n' "${shown[@]}" | median)
echo "index.html: $size bytes"
echo "values shown $v ms after navigation began (median; runs: ${shown[*]} ms)"
echo "browser run: median $p s (runs: ${page[*]}); empty page: median $e s"
