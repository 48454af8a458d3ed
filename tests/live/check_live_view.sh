#!/usr/bin/env bash
# The live window under Xvfb, driven by xdotool as a user's mouse and keys would drive it:
#  - S saves the buffers, and they are `tessera render`'s files, byte for byte; the window's own
#    pixels of the image (screenshot.png, read back from the frame on screen) equal final.png;
#  - a click on the image prints that pixel's values, and its depth is what `tessera trace`
#    finds there;
#  - a click on the SSAO-samples slider renders again with the new count, and that frame is
#    `tessera render --ssao-samples N`'s;
#  - key 1 puts the albedo buffer on screen; a drag orbits the camera and Home brings back the
#    file's camera, and its image; Ctrl+Q quits with status 0.
#   check_live_view.sh TESSERA WORK_DIR
set -euo pipefail
tessera=$(realpath "$1") work=$2 self=$(realpath "$0")
if [[ -z ${TESSERA_IN_XVFB:-} ]]; then
  TESSERA_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1600x1000x24" "$self" "$tessera" "$work"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
source "$(dirname "$self")/live_lib.sh"
size=(--width 320 --height 240 --threads 2)
start_viewer "$tessera" cornell "${size[@]}" --out saved

# 1. The first frame, saved, is tessera render's.
"$tessera" render cornell "${size[@]}" --out ref16 --quiet
press s save
for f in final albedo normal depth ssao ssao_blur lighting; do
  cmp -s "saved/$f.png" "ref16/$f.png" || fail "saved/$f.png differs from tessera render's"
done
"$tessera" compare saved/screenshot.png ref16/final.png --fail 0 >/dev/null || fail "the window's pixels differ from final.png"

# 2. A click shows that pixel's values.
# As a hand would: the pointer rests on the spot for a frame before the button goes down.
click() { xdotool mousemove --window "$win" "$1" "$2"; sleep 0.3; xdotool click 1; }
frames=$(count '^frame ')
click 100 120
line=$(await '^pixel 100,120:')
await_more '^frame ' "$frames"  # the click also renders the pixel's trace: wait for that frame
depth=$(sed -E 's/.* depth=([^ ]+).*/\1/' <<<"$line")
traced=$("$tessera" trace cornell "${size[@]}" --pixel 100,120 | sed -n -E 's/.*depth buffer holds ([0-9.e+-]+).*/\1/p' | head -1)
[[ $(awk -v d="$traced" 'BEGIN { printf "%.6g", d }') == "$depth" ]] || fail "clicked depth $depth, tessera trace: $traced"

# 3. A slider change renders again.
read -r _ _ x y w h < <(await '^control --ssao-samples ')
frames=$(count '^frame ')
click $((x + w * 3 / 4)) $((y + h / 2))
await_more '^frame ' "$frames"
samples=$(grep '^frame ' echo.log | tail -1 | sed -E 's/.* samples ([0-9]+) .*/\1/')
[[ $samples != 16 ]] || fail "the slider click did not change the sample count"
xdotool mousemove --window "$win" 5 5
press s save
"$tessera" render cornell "${size[@]}" --ssao-samples "$samples" --out "ref$samples" --quiet
cmp -s saved/final.png "ref$samples/final.png" || fail "after the slider: final.png differs from --ssao-samples $samples"
cmp -s saved/final.png ref16/final.png && fail "after the slider: the image did not change"

# 4. Key 1 shows the albedo buffer (Escape first lets go of the picked pixel and its marks).
press Escape
press 1
press s save
"$tessera" compare saved/screenshot.png saved/albedo.png --fail 0 >/dev/null || fail "key 1: the window does not show albedo.png"

# 5. A drag orbits; Home returns to the file's camera. Each wait is for a frame printed after
# the input: the log already holds frames of the file's camera from before the drag.
orbit_frames=$(count "^frame .* camera 'viewer")
xdotool mousemove --window "$win" 160 120
sleep 0.3
xdotool mousedown 1 mousemove --window "$win" 200 130 sleep 0.1 mousemove --window "$win" 240 140 sleep 0.1 mouseup 1
await_more "^frame .* camera 'viewer" "$orbit_frames"
home_frames=$(count "^frame .* samples $samples .* camera 'cornell'")
press Home
await_more "^frame .* samples $samples .* camera 'cornell'" "$home_frames"
press s save
cmp -s saved/final.png "ref$samples/final.png" || fail "Home: the file's camera does not give its image back"

# 6. Ctrl+Q ends it cleanly.
quit_viewer
echo "live view: saved buffers equal tessera render's, the window shows them, click, slider, buffer key and camera work"
