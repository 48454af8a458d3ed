#!/usr/bin/env bash
# check_starters.sh ROOT TOOL: no starter's comments spell out its lab's solution
# (labs/tools/solution_check.cpp, --starters), and the check finds one that does: a copy of
# lab 6 whose TODO quotes the edge function in a handout's notation, without the '*'.
set -u
root=$1 tool=$2
fail=0
"$tool" --starters "$root/labs/labs.txt" "$root" || { echo "FAIL: a starter's TODO holds its solution (above)"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/labs/lab06_raster" "$tmp/engine/raster"
grep lab06_raster "$root/labs/labs.txt" >"$tmp/labs/labs.txt"
cp "$root/engine/raster/coverage_rules.cpp" "$tmp/engine/raster/"
sed 's|^\(Int edge_function.*\)$|\1\n    // TODO 1: (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x), in integers.|' \
  "$root/labs/lab06_raster/coverage_rules.cpp" >"$tmp/labs/lab06_raster/coverage_rules.cpp"
out=$("$tool" --starters "$tmp/labs/labs.txt" "$tmp")
rc=$?
[[ $rc -eq 1 ]] || { echo "FAIL: a starter quoting the edge function passed the check (exit $rc)"; fail=1; }
grep -q "labs/lab06_raster/coverage_rules.cpp: a comment spells out" <<<"$out" ||
  { echo "FAIL: the check did not name the starter that quotes the solution:"; echo "$out"; fail=1; }
[[ $fail -eq 0 ]] && echo "starters state contracts: OK"
exit $fail
