#!/usr/bin/env bash
# expect_mutant.sh ID MUTANT_GRADER STARTER_GRADER EXPECTED_DIR OUT_DIR: the grader of a
# solution with one known mistake fails, names that mistake ("[mistake: ID]") and no other, and scores
# above the untouched starter and below full marks (partial credit that follows the mistake).
set -u
id=$1 mutant=$2 starter=$3 expected=$4 out=$5
rm -rf "$out"
output=$("$mutant" --expected "$expected" --out "$out" 2>&1)
got=$?
echo "$output"
fail=0
[[ $got -eq 1 ]] || { echo "FAIL: the grader exited $got on the mutant '$id', expected 1"; fail=1; }
grep -qF "[mistake: $id]" <<<"$output" || { echo "FAIL: the grader does not name the mistake '$id'"; fail=1; }
others=$(grep -o '\[mistake: [a-z0-9-]*\]' <<<"$output" | sort -u | grep -vF "[mistake: $id]" | tr '\n' ' ')
[[ -z $others ]] || { echo "FAIL: the grader also names $others: one mistake, one name"; fail=1; }
score=$(sed -n 's/^score: \([0-9]*\)\/\([0-9]*\).*/\1 \2/p' <<<"$output")
read -r earned total <<<"$score"
starter_score=$("$starter" --expected "$expected" --out "$out/starter" 2>&1 | sed -n 's/^score: \([0-9]*\)\/.*/\1/p')
[[ -n $earned && -n $starter_score ]] || { echo "FAIL: no score line"; exit 1; }
[[ $earned -gt $starter_score && $earned -lt $total ]] ||
  { echo "FAIL: the mutant '$id' scores $earned/$total, the starter $starter_score: one mistake should score between them"; fail=1; }
[[ $fail -eq 0 ]] && echo "mutant '$id' recognised: $earned/$total (starter $starter_score)"
exit $fail
