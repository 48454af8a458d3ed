#!/usr/bin/env bash
# The Gradescope bundle of lab 2, tried in a directory laid out as Gradescope lays out
# /autograder (AUTOGRADER_ROOT): unzipped into source/, setup.sh run once (it builds the
# grader from the student kit inside the bundle), then run_autograder on four submissions:
# the solution (full marks), the starter (less), a file that does not compile and an upload
# without the file (0, with the reason). Each results.json must be valid Gradescope output.
# It builds the engine from scratch (minutes): opt-in, -DTESSERA_BUNDLE_TEST=ON.
#   check_gradescope_bundle.sh REPO_ROOT CHECKER WORK_DIR
set -euo pipefail
root=$1 checker=$2 work=$3
rm -rf "$work"
mkdir -p "$work/autograder/source"
fail() { echo "FAIL: $*"; exit 1; }
"$root/scripts/lab.sh" gradescope 2 "$work/bundle.zip"
ag=$work/autograder
(cd "$ag/source" && cmake -E tar xf "$work/bundle.zip")
[[ -x $ag/source/setup.sh && -x $ag/source/run_autograder && -d $ag/source/tessera ]] || fail "the zip's root lacks setup.sh, run_autograder or the kit"
[[ ! -e $ag/source/tessera/shaders_cpp/ssao_kernel.cpp ]] || ! cmp -s "$ag/source/tessera/shaders_cpp/ssao_kernel.cpp" "$root/shaders_cpp/ssao_kernel.cpp" ||
  fail "the bundle holds the solution"
export AUTOGRADER_ROOT=$ag TESSERA_NO_STUDENT_USER=1
bash "$ag/source/setup.sh"
cp "$ag/source/run_autograder" "$ag/run_autograder"
grade() {  # name, then the files of the submission
  local name=$1
  shift
  rm -rf "$ag/submission" "$ag/results"
  mkdir -p "$ag/submission"
  [[ $# -eq 0 ]] || cp "$@" "$ag/submission/"
  "$ag/run_autograder"
  cp "$ag/results/results.json" "$work/$name.json"
}
grade solution "$root/shaders_cpp/ssao_kernel.cpp"
grade starter "$root/labs/lab02_ssao_kernel/ssao_kernel.cpp"
{ cat "$root/shaders_cpp/ssao_kernel.cpp"; echo "not C++"; } >"$work/ssao_kernel.cpp"
grade broken "$work/ssao_kernel.cpp"
grade empty
"$checker" gradescope "$work/solution.json" 18 18
"$checker" gradescope "$work/starter.json"
"$checker" gradescope "$work/broken.json" 0 0
"$checker" gradescope "$work/empty.json" 0 0
grep -q "does not compile" "$work/broken.json" || fail "the compile error is not reported"
grep -q "No file named ssao_kernel.cpp" "$work/empty.json" || fail "the missing file is not reported"
echo "gradescope bundle: setup, then 4 submissions graded as expected"
