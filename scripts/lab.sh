#!/usr/bin/env bash
# The labs (labs/README.md).
#   scripts/lab.sh list                      the labs, and the file each one has you write
#   scripts/lab.sh grade LAB [--solution] [--format text|json|gradescope|github|prairielearn]
#                  [--results FILE] [--check N.K]
#                                            build and grade your file (or the reference solution)
#   scripts/lab.sh view LAB [--solution] [tessera view options]
#                                            build, grade, and open the grade in the live window:
#                                            yours / the reference (R), the difference (D)
#   scripts/lab.sh build LAB                 build the lab's grader only (CI set-up steps)
#   scripts/lab.sh expected [LAB...]         instructors: rewrite labs/*/expected from the solutions
#   scripts/lab.sh kit DIR                   instructors: a student kit in DIR, without solutions
#   scripts/lab.sh grade-all LAB DIR [--jobs J] [--timeout S] [--out OUT]
#                                            instructors: grade every submission in DIR (gradebook.csv)
#   scripts/lab.sh gradescope LAB OUT.zip    instructors: a Gradescope autograder bundle
#   scripts/lab.sh classroom LAB DIR         instructors: a GitHub Classroom workflow in DIR
# LAB is a number (3), a short name (lab03) or the folder name (lab03_ssao).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

source scripts/lab-lib.sh

cmd=${1:-}
shift || true
case $cmd in
  list)
    labs | while read -r lab real; do printf '%-20s %s\n' "$lab" "$(student_file "$lab")"; done ;;
  grade)
    [[ $# -ge 1 ]] || { echo "usage: scripts/lab.sh grade LAB [--solution] [--format F] [--results FILE] [--check N.K]" >&2; exit 2; }
    lab=$(resolve "$1")
    shift
    target=${lab}_grader
    pass=()
    while [[ $# -gt 0 ]]; do
      case $1 in
        --solution) target=${lab}_grader_solution ;;
        --format|--results|--check) [[ $# -ge 2 ]] || { echo "lab.sh: $1 needs a value" >&2; exit 2; }; pass+=("$1" "$2"); shift ;;
        *) echo "lab.sh grade: unknown option $1" >&2; exit 2 ;;
      esac
      shift
    done
    if [[ $target == *_solution ]]; then
      [[ -f labs/KIT ]] && { echo "lab.sh: a student kit has no solutions" >&2; exit 2; }
      echo "grading the reference solution of $lab"
    else
      echo "grading $(student_file "$lab")"
    fi
    build "$target"
    exec "build/release/labs/$target" --out "out/$lab" --expected "labs/$lab/expected" "${pass[@]}" ;;
  view)
    [[ $# -ge 1 ]] || { echo "usage: scripts/lab.sh view LAB [--solution] [tessera view options]" >&2; exit 2; }
    lab=$(resolve "$1")
    shift
    target=${lab}_grader
    if [[ ${1:-} == --solution ]]; then
      [[ -f labs/KIT ]] && { echo "lab.sh: a student kit has no solutions" >&2; exit 2; }
      target=${lab}_grader_solution
      shift
    fi
    [[ -f labs/KIT ]] && scripts/install-deps.sh --viewer  # a kit builds without the window's packages
    build "$target" tessera
    # A failed check is what the window is for; a grader that crashes is not.
    status=0
    "build/release/labs/$target" --out "out/$lab" --expected "labs/$lab/expected" || status=$?
    [[ $status -le 1 ]] || { echo "lab.sh: the grader of $lab stopped with status $status; the window shows the checks that ran" >&2; }
    exec build/release/engine/tessera view --lab "$lab" --grade "out/$lab" "$@" ;;
  build)
    [[ $# -eq 1 ]] || { echo "usage: scripts/lab.sh build LAB" >&2; exit 2; }
    lab=$(resolve "$1")
    build "${lab}_grader"
    echo "built build/release/labs/${lab}_grader" ;;
  grade-all)
    exec scripts/lab-grade-all.sh "$@" ;;
  gradescope)
    exec scripts/lab-gradescope.sh "$@" ;;
  classroom)
    exec scripts/lab-classroom.sh "$@" ;;
  expected)
    [[ -f labs/KIT ]] && { echo "lab.sh: a student kit has no solutions" >&2; exit 2; }
    names=()
    if [[ $# -eq 0 ]]; then mapfile -t names < <(labs | awk '{ print $1 }'); else for l in "$@"; do names+=("$(resolve "$l")"); done; fi
    build "${names[@]/%/_grader_solution}"
    for lab in "${names[@]}"; do
      rm -rf "labs/$lab/expected"
      "build/release/labs/${lab}_grader_solution" --out "out/$lab" --expected "labs/$lab/expected" --write-expected >/dev/null
      echo "wrote labs/$lab/expected/"
    done ;;
  kit)
    [[ $# -eq 1 ]] || { echo "usage: scripts/lab.sh kit DIR" >&2; exit 2; }
    dest=$1
    [[ -e $dest ]] && { echo "lab.sh: $dest exists; give a new directory" >&2; exit 2; }
    mkdir -p "$dest"
    # The committed tree (not your working copy's edits), without the tests: they hold the
    # reference rasterizer and golden images of the finished pipeline.
    git archive HEAD | tar -x -C "$dest"
    rm -rf "$dest/tests" "$dest/.ci"
    labs | while read -r lab real; do
      # The starter takes the solution's place: the student edits the real file.
      cp "labs/$lab/$(basename "$real")" "$dest/$real"
      rm "$dest/labs/$lab/$(basename "$real")"
    done
    echo "Student kit: the lab files are at their place in the engine; see labs/README.md." >"$dest/labs/KIT"
    # The lecture map quotes the solutions' lines: in the kit, those rows point at the file only.
    awk -F' [|] ' -v files="$(labs | awk '{ print $2 }' | tr '\n' ' ')" '
      BEGIN { n = split(files, f, " "); for (i = 1; i <= n; i++) lab[f[i]] = 1 }
      /^[|] / { for (k in lab) if (index($0, "[`" k ":") > 0) { sub(/ [|] `[^|]*` [|]$/, " | (your code: the lab) |"); break } }
      { print }' docs/lecture-to-code.md >"$dest/docs/lecture-to-code.md"
    # Nothing in the kit may hold a solution, in any file and any form (labs/tools/solution_check.cpp).
    check=${SOLUTION_CHECK:-}
    [[ -n $check ]] || { build tessera_solution_check; check=build/release/labs/tessera_solution_check; }
    "$check" labs/labs.txt . "$dest" >&2 || { echo "lab.sh: the kit in $dest holds solution code (above)" >&2; exit 1; }
    echo "wrote a student kit to $dest (labs: $(labs | wc -l)); build and grade there with scripts/lab.sh grade LAB" ;;
  *)
    sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
    [[ -z $cmd ]] && exit 0 || exit 2 ;;
esac
