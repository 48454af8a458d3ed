#!/usr/bin/env bash
# scripts/lab.sh grade-all LAB DIR [--jobs J] [--timeout S] [--out OUT]
# Grades a class: every entry of DIR is one student's submission, a folder (holding the lab's
# file, found by its name anywhere inside) or a single file (named after the student). Each is
# compiled into a grader of its own (only the student's file is compiled again; the engine's
# objects are shared), then graded J at a time, each in its own folder OUT/<student>/, with
# S seconds and 4 GiB of address space. A submission that does not compile, crashes, hangs or
# writes into the repository earns 0 for what did not run, with the reason, and the batch goes
# on. Writes OUT/gradebook.csv (student, the points of every check, total, max, reason) and,
# per student, report.txt (the grader's report), results.json and compile.log.
# Default OUT: out/grade-all/<lab>. The grader runs the student's code in its own process: it
# catches accidents, not a submission built to forge its report (labs/README.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/lab-lib.sh

usage() { echo "usage: scripts/lab.sh grade-all LAB DIR [--jobs J] [--timeout S] [--out OUT]" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
lab=$(resolve "$1")
subs=$(cd "$2" && pwd) || { echo "lab.sh grade-all: no folder $2" >&2; exit 2; }
shift 2
jobs=2 timeout=120 out=out/grade-all/$lab
while [[ $# -gt 0 ]]; do
  case $1 in
    --jobs) jobs=${2:?}; shift ;;
    --timeout) timeout=${2:?}; shift ;;
    --out) out=${2:?}; shift ;;
    *) usage ;;
  esac
  shift
done
[[ -f labs/KIT ]] && { echo "lab.sh grade-all: grading needs the repository (the solutions), not a student kit" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ && $timeout =~ ^[1-9][0-9]*$ ]] || usage
real=$(labs | awk -v l="$lab" '$1 == l { print $2 }')
base=$(basename "$real")
mkdir -p "$out"
out=$(cd "$out" && pwd)
work=$root/build/release/lab_submissions/$lab
rm -rf "$work"
mkdir -p "$work"

# Every submission: its id (letters, digits, _ and - only), its file, or why there is none.
ids=() manifest=$work/manifest.tsv
: >"$manifest"
declare -A reason=()
for entry in "$subs"/*; do
  [[ -e $entry ]] || continue
  name=$(basename "$entry")
  [[ -d $entry ]] || name=${name%.*}
  id=$(printf '%s' "$name" | tr -c 'A-Za-z0-9_-' '_')
  while [[ -n ${reason[$id]+x} ]]; do id=${id}_; done
  ids+=("$id")
  reason[$id]=""
  rm -rf "${out:?}/$id"
  mkdir -p "$out/$id" "$work/$id"
  if [[ -d $entry ]]; then
    file=$(find "$entry" -type f -name "$base" | sort | head -1)
    [[ -n $file ]] || { reason[$id]="no $base in the folder"; continue; }
  else
    file=$entry
  fi
  cp "$file" "$work/$id/$base"
  printf 'grade_%s\t%s\t%s\n' "$(printf '%s' "$id" | tr '-' '_')" "$lab" "$work/$id/$base" >>"$manifest"
done
[[ ${#ids[@]} -gt 0 ]] || { echo "lab.sh grade-all: $subs holds no submissions" >&2; exit 2; }
echo "grade-all: ${#ids[@]} submissions of $lab ($base), $jobs at a time, ${timeout} s each"

# The submissions' graders exist only for this batch: the build goes back to none after it.
trap 'cmake --preset release -DTESSERA_LAB_SUBMISSIONS= >/dev/null 2>&1 || true' EXIT
scripts/install-deps.sh
cmake --preset release -DTESSERA_LAB_SUBMISSIONS="$manifest" >/dev/null
cmake --build --preset release -j"$jobs" --target "${lab}_grader_solution" tessera_gradebook >/dev/null
build/release/labs/${lab}_grader_solution --out "$work/reference" --expected "$root/labs/$lab/expected" \
  --format json --results "$out/reference.json" >/dev/null || { echo "grade-all: the reference solution fails its own grader" >&2; exit 1; }

# Compiling, one submission after another (each with J compiler jobs): a failure is that
# student's, with the compiler's first error as the reason.
for id in "${ids[@]}"; do
  [[ -z ${reason[$id]} ]] || continue
  target=grade_$(printf '%s' "$id" | tr '-' '_')
  if ! timeout $((timeout * 5)) cmake --build --preset release -j"$jobs" --target "$target" >"$out/$id/compile.log" 2>&1; then
    first=$(grep -m1 -E 'error|Error' "$out/$id/compile.log" | sed "s|$work/$id/||" | cut -c1-240 || true)
    reason[$id]="does not compile: ${first:-see compile.log}"
  fi
done

# Grading, J at a time, each in its own folder. A file changed in the repository's sources
# or expected data during the run is reported as a write outside the folder.
run_one() {
  local id=$1 target dir stamp rc=0 why="" touched
  target=grade_$(printf '%s' "$id" | tr '-' '_')
  dir=$out/$id
  stamp=$dir/.started
  touch "$stamp"
  (
    cd "$dir"
    ulimit -v 4194304
    exec timeout --kill-after=5 "$timeout" "$root/build/release/labs/$target" --out . --expected "$root/labs/$lab/expected" \
      --format json --results results.json
  ) >"$dir/report.txt" 2>&1 </dev/null || rc=$?
  case $rc in
    0|1) ;;
    124|137) why="timed out after $timeout s" ;;
    *) if [[ $rc -gt 128 ]]; then why="crashed (signal $((rc - 128)))"; else why="exit status $rc"; fi ;;
  esac
  touched=$(find "$root/labs" "$root/engine" "$root/shaders_cpp" "$root/scripts" "$root/CMakeLists.txt" -newer "$stamp" -type f 2>/dev/null | head -3 | sed "s|$root/||" | tr '\n' ' ')
  if [[ -n $touched ]]; then why="wrote outside its folder: $touched"; rm -f "$dir/results.json"; fi
  printf '%s' "$why" >"$dir/reason.txt"
  rm -f "$stamp"
}
export -f run_one
export out root lab timeout
ready=()
for id in "${ids[@]}"; do
  if [[ -z ${reason[$id]} ]]; then ready+=("$id"); else printf '%s' "${reason[$id]}" >"$out/$id/reason.txt"; fi
done
# (bash's own "Aborted" notices for crashing graders are dropped: the reason says it.)
if [[ ${#ready[@]} -gt 0 ]]; then printf '%s\n' "${ready[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one "$1"' _ {} 2>/dev/null; fi

args=()
for id in "${ids[@]}"; do args+=("$id" "$out/$id/results.json" "$(cat "$out/$id/reason.txt")"); done
build/release/labs/tessera_gradebook "$out/reference.json" "$out/gradebook.csv" "${args[@]}"
echo "wrote $out/gradebook.csv (${#ids[@]} students) and a report per student in $out/<student>/"
