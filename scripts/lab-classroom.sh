#!/usr/bin/env bash
# scripts/lab.sh classroom LAB DIR
# A GitHub Classroom autograding workflow for one lab, written to DIR/.github/workflows/
# classroom.yml (the layout GitHub Classroom generates: "Autograding Tests", job
# run-autograding-tests). The job runs in a Debian 12 container (the packages Tessera builds
# with), builds the lab's grader once, then has one education/autograding-command-grader step
# per check of the lab (`scripts/lab.sh grade LAB --check N.K`, all or nothing, worth the
# check's points), and the grading reporter sums them. Commit DIR's .github with the student
# kit (scripts/lab.sh kit) as the assignment's template repository.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/lab-lib.sh

[[ $# -eq 2 ]] || { echo "usage: scripts/lab.sh classroom LAB DIR" >&2; exit 2; }
lab=$(resolve "$1")
dest=$2
[[ -f labs/KIT ]] && { echo "lab.sh classroom: run it in the repository (it reads the checks from the solution's grader)" >&2; exit 2; }
build "${lab}_grader_solution" tessera_gradebook
checks=$(mktemp)
trap 'rm -f "$checks"' EXIT
build/release/labs/${lab}_grader_solution --out "out/$lab" --expected "labs/$lab/expected" --format json --results "$checks" >/dev/null
# "number<TAB>points<TAB>name" per check, from the grader's own list.
list=$(build/release/labs/tessera_gradebook --list "$checks")
mkdir -p "$dest/.github/workflows"
wf=$dest/.github/workflows/classroom.yml
{
  cat <<HEAD
# Written by scripts/lab.sh classroom $lab: one step per check of $lab, worth its points.
name: Autograding Tests
on: [push, repository_dispatch, workflow_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    if: github.actor != 'github-classroom[bot]'
    container: debian:12
    steps:
      - name: Tools for checkout
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - name: Checkout code
        uses: actions/checkout@v4
      - name: Build the grader
        run: scripts/lab.sh build $lab
HEAD
  ids=()
  while IFS=$'\t' read -r number points name; do
    id=check-${number//./-}
    ids+=("$id")
    # YAML single-quoted scalars: a quote is written twice.
    printf "      - name: '%s'\n        id: %s\n        uses: classroom-resources/autograding-command-grader@v1\n" "${name//\'/\'\'}" "$id"
    printf "        with:\n          test-name: '%s %s'\n          command: scripts/lab.sh grade %s --check %s\n          timeout: 10\n          max-score: %s\n" \
      "$number" "${name//\'/\'\'}" "$lab" "$number" "$points"
  done <<<"$list"
  echo "      - name: Autograding Reporter"
  echo "        uses: classroom-resources/autograding-grading-reporter@v1"
  echo "        env:"
  for id in "${ids[@]}"; do
    upper=$(printf '%s' "$id" | tr 'a-z' 'A-Z')  # the reporter reads <STEP-ID-UPPERCASED>_RESULTS
    echo "          ${upper}_RESULTS: \"\${{steps.$id.outputs.result}}\""
  done
  echo "        with:"
  echo "          runners: $(IFS=,; echo "${ids[*]}")"
} >"$wf"
echo "wrote $wf ($(wc -l <<<"$list") checks of $lab)"
