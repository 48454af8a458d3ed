#!/usr/bin/env bash
# expect.sh STATUS PATTERN OUTDIR -- COMMAND...
# Runs COMMAND; passes when it exits with STATUS, its output contains PATTERN (fixed string),
# and, when OUTDIR is not "-", OUTDIR holds no file afterwards (no half-written output).
set -u
status=$1 pattern=$2 outdir=$3
shift 4
[[ "$outdir" != "-" ]] && rm -rf "$outdir"
output=$("$@" 2>&1)
got=$?
fail=0
if [[ $got -ne $status ]]; then echo "FAIL: exit status $got, expected $status"; fail=1; fi
if ! grep -qF -- "$pattern" <<<"$output"; then echo "FAIL: output lacks '$pattern'"; fail=1; fi
if [[ "$outdir" != "-" && -d "$outdir" && -n "$(ls -A "$outdir")" ]]; then
  echo "FAIL: files left in $outdir:"; ls -A "$outdir"; fail=1
fi
echo "--- output of: $*"
echo "$output"
exit $fail
