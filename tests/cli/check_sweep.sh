#!/usr/bin/env bash
# check_sweep.sh DIR CONFIGS: a sweep's outputs are all there and well formed: CONFIGS rows
# in sweep.csv with finite numbers, at least one on the Pareto front, the charts valid.
set -u
dir=$1 configs=$2
fail=0
for f in sweep.csv error_vs_time.svg error_vs_time.png realism_vs_time.svg realism_vs_time.png report.md \
         ground_truth_ao.exr ground_truth_ao.png pathtrace.exr pathtrace.png deferred_final.png final_error.png \
         deferred_final_ao_all.png final_error_ao_all.png deferred_final_no_ssao.png final_error_no_ssao.png; do
  [[ -s "$dir/$f" ]] || { echo "FAIL: missing $dir/$f"; fail=1; }
done
rows=$(($(wc -l <"$dir/sweep.csv") - 1))
[[ $rows -eq $configs ]] || { echo "FAIL: $rows rows in sweep.csv, expected $configs"; fail=1; }
# Every field after the quoted name is a number (PSNR may be inf for a perfect match).
bad=$(tail -n +2 "$dir/sweep.csv" | sed 's/^"[^"]*",//' | tr ',' '\n' | grep -cvE '^(-?[0-9.e+-]+|inf|kernel|gtao|raymarch|biased|unbiased|sphere|-|4x4|none|box4|bilateral|full|half)$')
[[ $bad -eq 0 ]] || { echo "FAIL: $bad malformed fields in sweep.csv"; fail=1; }
grep -qE ',1$' "$dir/sweep.csv" || { echo "FAIL: no configuration on the Pareto front"; fail=1; }
grep -q '</svg>' "$dir/error_vs_time.svg" || { echo "FAIL: error_vs_time.svg is not a complete SVG"; fail=1; }
grep -q 'Pareto front' "$dir/error_vs_time.svg" || { echo "FAIL: the chart does not mark the Pareto front"; fail=1; }
for row in 'deferred, AO on ambient' 'deferred, AO on all (lecture)' 'deferred, no SSAO'; do
  grep -qF "| $row (median)" "$dir/report.md" || { echo "FAIL: report.md's whole-image table lacks '$row'"; fail=1; }
done
! ls -A "$dir" | grep -q tmp || { echo "FAIL: temporary files left in $dir"; fail=1; }
[[ $fail -eq 0 ]] && echo "sweep outputs OK: $rows configurations"
exit $fail
