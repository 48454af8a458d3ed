#!/usr/bin/env bash
# check_kit.sh ROOT DIR SOLUTION_CHECK: `scripts/lab.sh kit` writes a kit with every lab file
# replaced by its starter, no tests and no solution anywhere (by content: SOLUTION_CHECK,
# labs/tools/solution_check.cpp), and the kit configures with the graders only.
set -u
root=$1 kit=$2
export SOLUTION_CHECK=$3
rm -rf "$kit"
cd "$root"
scripts/lab.sh kit "$kit" || { echo "FAIL: the kit command failed"; exit 1; }
fail=0
[[ -f $kit/labs/KIT ]] || { echo "FAIL: no labs/KIT marker"; fail=1; }
[[ ! -e $kit/tests ]] || { echo "FAIL: the kit has tests/"; fail=1; }
while read -r lab real; do
  starter=$(git show "HEAD:labs/$lab/$(basename "$real")")
  [[ "$(cat "$kit/$real")" == "$starter" ]] || { echo "FAIL: $kit/$real is not the starter of $lab"; fail=1; }
  # No file anywhere in the kit may be the solution.
  git show "HEAD:$real" >"$kit.solution"
  while read -r f; do
    cmp -s "$f" "$kit.solution" && { echo "FAIL: $f is the solution of $lab"; fail=1; }
  done < <(find "$kit" -name "$(basename "$real")")
  [[ ! -e $kit/labs/$lab/$(basename "$real") ]] || { echo "FAIL: $lab's starter is still in labs/ (two files to edit)"; fail=1; }
  [[ -d $kit/labs/$lab/expected ]] || { echo "FAIL: $lab has no expected files in the kit"; fail=1; }
done < <(grep -E '^lab' labs/labs.txt)
# It configures: graders for the student's files, no solution graders, no tests.
cmake -S "$kit" -B "$kit/build" -DCMAKE_BUILD_TYPE=Release >"$kit/configure.log" 2>&1 || { echo "FAIL: the kit does not configure"; cat "$kit/configure.log"; exit 1; }
targets=$(cmake --build "$kit/build" --target help)
grep -q 'lab03_ssao_grader$' <<<"$targets" || { echo "FAIL: no lab03_ssao_grader target in the kit"; fail=1; }
! grep -q '_grader_solution' <<<"$targets" || { echo "FAIL: the kit has solution graders"; fail=1; }
! grep -q 'tessera_unit_tests' <<<"$targets" || { echo "FAIL: the kit builds the test suite"; fail=1; }
rm -f "$kit.solution"
# The content check can fail: run on this tree, where the solutions are, it finds each lab's.
found=$("$SOLUTION_CHECK" labs/labs.txt . . 2>&1 | tail -1)
while read -r lab real; do
  grep -q " $lab:[1-9]" <<<"$found" || { echo "FAIL: the content check does not find $lab's solution in the tree that holds it: $found"; fail=1; }
done < <(grep -E '^lab' labs/labs.txt)
[[ $fail -eq 0 ]] && echo "kit OK: $kit"
exit $fail
