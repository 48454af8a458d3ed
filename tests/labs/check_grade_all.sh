#!/usr/bin/env bash
# scripts/lab.sh grade-all on a generated class of lab 2 (the SSAO kernel): a correct
# submission (as a single file, and as a folder with the file deep inside), the untouched
# starter, one that crashes part-way, one that never returns, one that does not compile, and
# a folder without the file. The gradebook must give each what it earned and the reason.
#   check_grade_all.sh REPO_ROOT WORK_DIR
set -euo pipefail
root=$1 work=$2
rm -rf "$work"
mkdir -p "$work/class/dana/src" "$work/class/erin"
sol=$root/shaders_cpp/ssao_kernel.cpp
cp "$sol" "$work/class/alice.cpp"
cp "$sol" "$work/class/dana/src/ssao_kernel.cpp"
cp "$root/labs/lab02_ssao_kernel/ssao_kernel.cpp" "$work/class/bob.cpp"
# The noise texture is made after the kernel's checks: these two earn those checks first.
noise='^NoiseTexture make_ssao_noise(int kernel_samples, std::uint64_t seed) {$'
grep -q "$noise" "$sol" || { echo "FAIL: make_ssao_noise's first line changed; update this test"; exit 1; }
sed -e "1i #include <cstdlib>" -e "s/$noise/&\n    std::abort();/" "$sol" >"$work/class/carol.cpp"
sed "s/$noise/&\n    for (volatile int spin = 0; spin >= 0; spin = 0) {}/" "$sol" >"$work/class/frank.cpp"
{ cat "$sol"; echo "this line is not C++"; } >"$work/class/gina.cpp"
touch "$work/class/erin/README.txt"

"$root/scripts/lab.sh" grade-all 2 "$work/class" --jobs 2 --timeout 20 --out "$work/out"
book=$work/out/gradebook.csv
cat "$book"
fail() { echo "FAIL: $*"; exit 1; }
row() { grep "^$1," "$book" || fail "no row for $1"; }
# Counted from each row's end (the header's check names may hold quoted commas; these
# reasons hold none): ..., total, max, reason.
from_end() { awk -F, -v k="$2" '{ print $(NF - k) }' <<<"$(row "$1")"; }
total() { from_end "$1" 2; }
reason() { from_end "$1" 0; }
max=$(from_end alice 1)
[[ $(total alice) == "$max" && -z $(reason alice) ]] || fail "alice (the solution) should have $max/$max and no reason"
[[ $(total dana) == "$max" ]] || fail "dana (the solution, in a folder) should have $max/$max"
[[ $(total bob) -lt $max && -z $(reason bob) ]] || fail "bob (the starter) should lose points, with no reason"
[[ $(row carol) == *"crashed (signal 6)"* ]] || fail "carol should be reported as crashed"
[[ $(total carol) -gt 0 && $(total carol) -lt $max ]] || fail "carol should keep the points of the checks before the crash"
[[ $(row frank) == *"timed out after 20 s"* ]] || fail "frank should be reported as timed out"
[[ $(row gina) == *"does not compile"* && $(total gina) == 0 ]] || fail "gina should get 0: does not compile"
[[ $(row erin) == *"no ssao_kernel.cpp in the folder"* && $(total erin) == 0 ]] || fail "erin's folder has no file"
[[ -s $work/out/carol/report.txt && -s $work/out/gina/compile.log ]] || fail "per-student reports missing"
echo "grade-all: gradebook as expected for 7 submissions"
