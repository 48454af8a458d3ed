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
fail() { echo "FAIL: $*"; echo "--- viewer output:"; cat echo.log 2>/dev/null; exit 1; }

# No grade yet: refused, naming the file, with no window.
if "$tessera" view --lab 3 --labs "$labs" --grade nowhere >refused.log 2>&1; then fail "--lab without a grade was accepted"; fi
grep -q "nowhere/compared.json" refused.log || { cat refused.log; fail "the refusal does not name nowhere/compared.json"; }

"$grader" --out grade --expected "$labs/lab03_ssao/expected" >grade.log || true
graded=$(grep -o 'ao differs from the reference on [^;]*' grade.log) || { cat grade.log; fail "the starter's grade has no failed AO comparison"; }

ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "$tessera" view --lab 3 --labs "$labs" --grade grade \
  --width 320 --height 240 --threads 2 --echo --out saved >echo.log 2>&1 &
viewer=$!
trap 'kill $viewer 2>/dev/null || true' EXIT
count() { grep -E -c "$1" echo.log || true; }
await() {  # until a line matches $1 (60 s at most); prints the last match
  for _ in $(seq 600); do
    if grep -E -q "$1" echo.log; then grep -E "$1" echo.log | tail -1; return 0; fi
    kill -0 $viewer 2>/dev/null || fail "the viewer exited while waiting for '$1'"
    sleep 0.1
  done
  fail "no line matching '$1' within 60 s"
}
save() {  # S, then wait for the save
  local before; before=$(count '^saved ')
  xdotool key --window "$win" s
  for _ in $(seq 300); do [[ $(count '^saved ') -gt $before ]] && return 0; sleep 0.1; done
  fail "S: nothing saved"
}
shows() {  # the window's image is saved/$1.png
  "$tessera" compare saved/screenshot.png "saved/$1.png" --fail 0 >/dev/null || fail "the window does not show $1.png"
}

line=$(await '^lab ao yours: ')
[[ $line == *"$graded"* ]] || fail "the window says '$line', the grade said '$graded'"
read -r _ _ _ _ _ _ scale < <(await '^window .* scale ')
await '^frame 1:' >/dev/null
win=$(xdotool search --sync --name '^Tessera$' | head -1)

save
shows lab_ao_yours
xdotool key --window "$win" r
await '^lab ao reference: ' >/dev/null
save
shows lab_ao_reference
cmp -s saved/lab_ao_yours.png saved/lab_ao_reference.png && fail "R: the reference looks like the failing starter's image"
xdotool key --window "$win" d
await '^lab ao difference: ' >/dev/null
save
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
xdotool key --window "$win" Escape 1
save
shows albedo  # the first of the frame's buffers (io/frame_pictures)

xdotool key --window "$win" ctrl+q 2>/dev/null || true
for _ in $(seq 300); do kill -0 $viewer 2>/dev/null || break; sleep 0.1; done
kill -0 $viewer 2>/dev/null && fail "Ctrl+Q: the viewer is still running"
status=0
wait $viewer || status=$?
[[ $status -eq 0 ]] || fail "the viewer exited with status $status"
echo "lab view: the grader's figure, yours / reference / difference (the grader's picture), the worst pixel, back to the frame"
