#!/usr/bin/env bash
# Lab mode of the live window (tessera view --lab) under Xvfb, driven by xdotool: the grade
# of lab 3's untouched starter (it fails the golden-image check) opened in the window.
#  - the window states the grader's own figure for the image (the same text the grade printed);
#  - the image on screen is yours, then the reference after R, then the difference after D,
#    and that difference is the grader's own ao_diff.png; the three are not all alike;
#  - a click on the grade's worst pixel prints that pixel's values, whose difference is the
#    grader's worst;
#  - key 1 goes back to the live frame's first buffer, albedo;
#  - without a grade, --lab is refused before a window opens, naming the file.
#   check_lab_view.sh TESSERA GRADER LABS_DIR WORK_DIR
set -euo pipefail
tessera=$(realpath "$1") grader=$(realpath "$2") labs=$(realpath "$3") work=$4 self=$(realpath "$0")
if [[ -z ${TESSERA_IN_XVFB:-} ]]; then
  TESSERA_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1600x1000x24" "$self" "$tessera" "$grader" "$labs" "$work"
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
source "$(dirname "$self")/live_lib.sh"

# No grade yet: refused, naming the file, with no window.
if "$tessera" view --lab 3 --labs "$labs" --grade nowhere >refused.log 2>&1; then fail "--lab without a grade was accepted"; fi
grep -q "nowhere/compared.json" refused.log || { cat refused.log; fail "the refusal does not name nowhere/compared.json"; }

"$grader" --out grade --expected "$labs/lab03_ssao/expected" >grade.log || true
graded=$(grep -o 'ao differs from the reference on [^;]*' grade.log) || { cat grade.log; fail "the starter's grade has no failed AO comparison"; }

start_viewer "$tessera" --lab 3 --labs "$labs" --grade grade --width 320 --height 240 --threads 2 --out saved
shows() {  # the window's image is saved/$1.png
  "$tessera" compare saved/screenshot.png "saved/$1.png" --fail 0 >/dev/null || fail "the window does not show $1.png"
}

line=$(await '^lab ao yours: ')
[[ $line == *"$graded"* ]] || fail "the window says '$line', the grade said '$graded'"
read -r _ _ _ _ _ _ scale < <(await '^window .* scale ')
await '^frame 1:' >/dev/null

press s save
shows lab_ao_yours
press r
await '^lab ao reference: ' >/dev/null
press s save
shows lab_ao_reference
cmp -s saved/lab_ao_yours.png saved/lab_ao_reference.png && fail "R: the reference looks like the failing starter's image"
press d
await '^lab ao difference: ' >/dev/null
press s save
shows lab_ao_difference
"$tessera" compare saved/lab_ao_difference.png grade/ao_diff.png --fail 0 >/dev/null || fail "D: the difference is not the grader's ao_diff.png"

# The grade's worst pixel, clicked at its square's centre.
read -r wx wy < <(sed -E 's/.*worst ([^ ]+) at pixel ([0-9]+),([0-9]+).*/\2 \3/' <<<"$graded")
worst=$(sed -E 's/.*worst ([^ ]+) at pixel.*/\1/' <<<"$graded")
xdotool mousemove --window "$win" $((wx * scale + scale / 2)) $((wy * scale + scale / 2))
sleep 0.3
xdotool click 1
picked=$(await "^lab pixel $wx,$wy ao: ")
got=$(sed -E 's/.* difference=([^ ]+).*/\1/' <<<"$picked")
[[ $(awk -v d="$got" 'BEGIN { printf "%.3g", d }') == "$worst" ]] || fail "pixel $wx,$wy: difference $got, the grade's worst $worst"

# Key 1: the live frame's first buffer again.
press Escape
press 1
press s save
shows albedo  # the first of the frame's buffers (io/frame_pictures)

quit_viewer
echo "lab view: the grader's figure, yours / reference / difference (the grader's picture), the worst pixel, back to the frame"
