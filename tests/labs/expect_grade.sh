#!/usr/bin/env bash
# expect_grade.sh STATUS GRADER EXPECTED_DIR OUT_DIR: the grader exits with STATUS; a failing
# grade (1) must name at least one failed check with its message, a passing one (0) none.
set -u
want=$1 grader=$2 expected=$3 out=$4
rm -rf "$out"
output=$("$grader" --expected "$expected" --out "$out" 2>&1)
got=$?
echo "$output"
[[ $got -eq $want ]] || { echo "FAIL: the grader exited $got, expected $want"; exit 1; }
if [[ $want -eq 1 ]]; then
  grep -q '\[FAIL\]' <<<"$output" || { echo "FAIL: no failed check was reported"; exit 1; }
  grep -qE '^score: [0-9]+/[0-9]+$' <<<"$output" || { echo "FAIL: no score line"; exit 1; }
else
  ! grep -q '\[FAIL\]' <<<"$output" || { echo "FAIL: a check failed"; exit 1; }
  grep -q 'every check passed' <<<"$output" || { echo "FAIL: no full score"; exit 1; }
  ! grep -qF '[mistake:' <<<"$output" || { echo "FAIL: a known mistake was diagnosed in a passing submission"; exit 1; }
fi
exit 0
