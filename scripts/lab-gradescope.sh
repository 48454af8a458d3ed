#!/usr/bin/env bash
# scripts/lab.sh gradescope LAB OUT.zip
# A Gradescope autograder bundle for one lab (Gradescope's autograder specification): at the
# zip's root setup.sh, which Gradescope runs once when it builds the autograder image (it
# installs the packages and builds the lab's grader from a student kit: no solutions), and
# run_autograder, which grades each submission: it finds the lab's file in
# /autograder/submission, compiles it into the grader (only that file is compiled again),
# runs the grader as an unprivileged user and writes /autograder/results/results.json (one
# test per check). A submission without the file, or one that does not compile, gets a
# results.json with 0 and the reason. AUTOGRADER_ROOT (default /autograder) moves the whole
# layout, to try a bundle locally (tests/labs/check_gradescope_bundle.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/lab-lib.sh

[[ $# -eq 2 && $2 == *.zip ]] || { echo "usage: scripts/lab.sh gradescope LAB OUT.zip" >&2; exit 2; }
lab=$(resolve "$1")
zip=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
real=$(labs | awk -v l="$lab" '$1 == l { print $2 }')
base=$(basename "$real")
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT

scripts/lab.sh kit "$stage/tessera" >/dev/null

cat >"$stage/setup.sh" <<SETUP
#!/usr/bin/env bash
# Gradescope: runs once, as root, when the autograder image is built.
set -euo pipefail
ag=\${AUTOGRADER_ROOT:-/autograder}
cd "\$ag/source/tessera"
scripts/install-deps.sh --build-only
cmake --preset release >/dev/null
cmake --build --preset release -j"\$(nproc)" --target ${lab}_grader >/dev/null
# The student's code runs as this user (Gradescope's best practices); TESSERA_NO_STUDENT_USER=1
# skips it (a local try of the bundle, tests/labs/check_gradescope_bundle.sh).
if [[ -z \${TESSERA_NO_STUDENT_USER:-} && \$(id -u) -eq 0 ]] && ! id student >/dev/null 2>&1; then useradd --create-home student; fi
echo "setup: built ${lab}_grader"
SETUP

cat >"$stage/run_autograder" <<'RUN'
#!/usr/bin/env bash
# Gradescope: runs for every submission; writes results/results.json in any case.
set -uo pipefail
ag=${AUTOGRADER_ROOT:-/autograder}
src=$ag/source/tessera
results=$ag/results/results.json
mkdir -p "$ag/results"
# A results.json for a submission that could not be graded at all.
give_zero() {
  local text
  text=$(printf '%s' "$1" | head -c 20000 | sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/\t/\\t/g' | tr -d '\r' | awk '{ printf "%s\\n", $0 }')
  printf '{"score": 0, "output": "%s", "output_format": "text", "tests": []}\n' "$text" >"$results"
  exit 0
}
file=$(find "$ag/submission" -type f -name "@BASE@" | sort | head -1)
[[ -n $file ]] || give_zero "No file named @BASE@ in your submission: upload your @BASE@ (the file this lab has you write)."
cp "$file" "$src/@REAL@"
cd "$src"
if ! cmake --build --preset release --target @LAB@_grader >"$ag/results/compile.log" 2>&1; then
  give_zero "Your @BASE@ does not compile:
$(grep -E -A3 'error' "$ag/results/compile.log" | grep -v -E '^g?make' | sed "s|$src/||g" | head -40)"
fi
run=()
if [[ -z ${TESSERA_NO_STUDENT_USER:-} && $(id -u) -eq 0 ]] && id student >/dev/null 2>&1; then
  run=(runuser -u student --)
  mkdir -p "$ag/results/out"
  chown -R student "$ag/results"
fi
"${run[@]}" timeout --kill-after=5 600 build/release/labs/@LAB@_grader --out "$ag/results/out" --expected labs/@LAB@/expected \
  --format gradescope --results "$results"
rc=$?
[[ -s $results ]] || give_zero "The grader stopped before it wrote any result (exit status $rc)."
exit 0
RUN
sed -i -e "s|@BASE@|$base|g" -e "s|@REAL@|$real|g" -e "s|@LAB@|$lab|g" "$stage/run_autograder"
chmod +x "$stage/setup.sh" "$stage/run_autograder"
rm -f "$zip"
# Gradescope wants the files at the zip's root, not a folder holding them.
(cd "$stage" && cmake -E tar cf "$zip" --format=zip setup.sh run_autograder tessera)
echo "wrote $zip: upload it as the autograder of $lab (labs/README.md, \"Gradescope\")"
