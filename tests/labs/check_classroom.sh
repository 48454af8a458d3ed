#!/usr/bin/env bash
# scripts/lab.sh classroom: the workflow has GitHub Classroom's shape (the job and triggers it
# generates), one command-grader step per check of the lab with the check's points (summing
# to the lab's total), and the reporter reads every step's result.
#   check_classroom.sh REPO_ROOT SOLUTION_GRADER WORK_DIR
set -euo pipefail
root=$1 solution=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$root/scripts/lab.sh" classroom 2 "$work/repo"
wf=$work/repo/.github/workflows/classroom.yml
"$solution" --out "$work/s" --expected "$root/labs/lab02_ssao_kernel/expected" --format json --results "$work/s.json" >/dev/null
checks=$(grep -c '"number"' "$work/s.json")
grep -q '^name: Autograding Tests$' "$wf" || fail "workflow name"
grep -q '^  run-autograding-tests:$' "$wf" || fail "job id"
grep -q "if: github.actor != 'github-classroom\[bot\]'" "$wf" || fail "the bot guard"
steps=$(grep -c 'uses: classroom-resources/autograding-command-grader@v1' "$wf")
[[ $steps -eq $checks ]] || fail "$steps grader steps for $checks checks"
points=$(awk '/max-score:/ { s += $2 } END { print s }' "$wf")
max=$(grep -m1 '"max_score"' "$work/s.json" | tr -dc '0-9')
[[ $points -eq $max ]] || fail "the steps are worth $points points, the lab $max"
for k in $(seq 1 "$checks"); do
  grep -q "command: scripts/lab.sh grade lab02_ssao_kernel --check 2.$k$" "$wf" || fail "no step for check 2.$k"
  grep -q "CHECK-2-$k""_RESULTS: \"\${{steps.check-2-$k.outputs.result}}\"" "$wf" || fail "the reporter does not read check 2.$k"
done
runners=$(sed -n 's/^ *runners: //p' "$wf" | tr ',' '\n' | wc -l)
[[ $runners -eq $checks ]] || fail "$runners runners for $checks checks"
if grep -nP '\t' "$wf"; then fail "tabs in YAML"; fi
echo "classroom workflow: $steps steps worth $points points"
