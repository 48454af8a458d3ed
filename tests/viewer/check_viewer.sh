#!/usr/bin/env bash
# check_viewer.sh TESSERA CHROMIUM DIR: renders the Cornell box with --viewer, opens index.html
# in headless Chromium with #click=X,Y (the page clicks that pixel of its canvas once the image
# has loaded), and checks that the values it shows are the frame's: the final colour exactly,
# the AO to half-float precision, against `tessera trace` for the same pixel.
set -u
tessera=$1 chromium=$2 dir=$3
x=20 y=30
rm -rf "$dir"
"$tessera" render cornell --width 64 --height 48 --threads 2 --viewer --quiet --out "$dir" || { echo "FAIL: render --viewer"; exit 1; }
[[ -s $dir/index.html ]] || { echo "FAIL: no index.html"; exit 1; }
! grep -qE '(src|href)="https?:' "$dir/index.html" || { echo "FAIL: the viewer loads something from the network"; exit 1; }
dom=$(timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
      --virtual-time-budget=10000 --user-data-dir="$dir/chromium-profile" --dump-dom "file://$dir/index.html#click=$x,$y" 2>/dev/null)
shown=$(sed -n '/id="values"/,/<\/pre>/p' <<<"$dom")
echo "$shown"
grep -q "pixel ($x, $y)" <<<"$shown" || { echo "FAIL: the viewer does not show pixel ($x, $y) after the click"; exit 1; }
trace=$("$tessera" trace cornell --width 64 --height 48 --threads 2 --pixel $x,$y)
want_final=$(sed -n 's/.*-> final (\([0-9]*\), \([0-9]*\), \([0-9]*\)).*/\1, \2, \3/p' <<<"$trace")
got_final=$(sed -n 's/^final: (\([0-9]*\), \([0-9]*\), \([0-9]*\), [0-9]*)/\1, \2, \3/p' <<<"$shown")
[[ -n $want_final && "$got_final" == "$want_final" ]] || { echo "FAIL: final shown as ($got_final), the frame has ($want_final)"; exit 1; }
want_ao=$(sed -n 's/^   AO = \([0-9.]*\).*/\1/p' <<<"$trace")
got_ao=$(sed -n 's/^ssao: \([0-9.]*\)$/\1/p' <<<"$shown")
awk -v a="$got_ao" -v b="$want_ao" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d < 0.002) }' ||
  { echo "FAIL: AO shown as $got_ao, the frame has $want_ao"; exit 1; }
echo "viewer OK: pixel ($x, $y) final ($got_final), AO $got_ao"
