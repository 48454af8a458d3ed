#!/usr/bin/env bash
# A lab's results in every platform's format, validated against the platform's documented
# fields (check_autograder_json), for the reference solution (full marks) and the starter
# (less); and --check N.K: exit 0 for a passing check, 1 for a failing one, 2 for no such check.
#   check_autograding.sh SOLUTION_GRADER STARTER_GRADER EXPECTED_DIR CHECKER WORK_DIR
set -euo pipefail
solution=$1 starter=$2 expected=$3 checker=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$solution" --out "$work/s" --expected "$expected" --format json --results "$work/s.json" >/dev/null
# The checker prints "FILE: valid FORMAT results, SCORE/MAX".
max=$("$checker" json "$work/s.json" | sed -n 's|.*, [0-9.]*/\([0-9.]*\)$|\1|p')
[[ -n $max && $max -gt 0 ]] || fail "no max_score in the solution's results"
for format in json gradescope github prairielearn; do
  "$solution" --out "$work/s" --expected "$expected" --format "$format" --results "$work/solution.$format.json" >/dev/null
  if [[ $format == prairielearn ]]; then "$checker" "$format" "$work/solution.$format.json"
  else "$checker" "$format" "$work/solution.$format.json" "$max" "$max"; fi
  "$starter" --out "$work/t" --expected "$expected" --format "$format" --results "$work/starter.$format.json" >/dev/null && fail "the starter passes"
  "$checker" "$format" "$work/starter.$format.json"
done
starter_score=$("$checker" gradescope "$work/starter.gradescope.json" | sed -n 's|.*, \([0-9.]*\)/[0-9.]*$|\1|p')
[[ $starter_score -lt $max ]] || fail "the starter's Gradescope score $starter_score is not below $max"
# Gradescope's results name every failing check with its message.
grep -q '"status": "failed"' "$work/starter.gradescope.json" || fail "no failed test in the starter's Gradescope results"
# One check at a time (GitHub Classroom's steps).
"$solution" --out "$work/c" --expected "$expected" --check 2.1 >/dev/null || fail "--check 2.1 fails for the solution"
set +e
"$starter" --out "$work/c" --expected "$expected" --check 2.3 >/dev/null; rc=$?
"$solution" --out "$work/c" --expected "$expected" --check 2.99 >/dev/null 2>&1; none=$?
set -e
[[ $rc -eq 1 ]] || fail "--check 2.3 of the starter should exit 1, got $rc"
[[ $none -eq 2 ]] || fail "--check 2.99 (no such check) should exit 2, got $none"
echo "autograding formats: valid for the solution ($max/$max) and the starter ($starter_score/$max)"
