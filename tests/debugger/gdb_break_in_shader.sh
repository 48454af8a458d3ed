#!/usr/bin/env bash
# gdb_break_in_shader.sh TESSERA STAGE SHADER [ARGS]: the recipe of docs/debugging.md in batch
# mode. Breaks in tessera_debug_break for pixel (20, 25) of STAGE, then `finish` and one
# `step`, and passes when gdb then stands in SHADER (and, if given, its frame shows ARGS).
set -u
tessera=$1 stage=$2 shader=$3 args=${4:-}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log=$(gdb -batch -nx -ex 'set pagination off' -ex 'break tessera_debug_break' -ex run -ex finish -ex step -ex 'bt 1' -ex kill \
  --args "$tessera" render cornell --width 64 --height 36 --threads 0 --break-pixel "20,25:$stage" --out "$out" --quiet 2>&1)
echo "$log" | tail -8
# gdb names the frame "SHADER (in=...)" or, with the parameter types, "SHADER(const In&, ...) (in=...)".
if echo "$log" | grep -E "^#0 .*${shader} ?\(" | grep -qF -- "$args"; then
  echo "PASS: stopped in $shader"
  exit 0
fi
echo "FAIL: gdb did not stop in $shader for pixel (20, 25)"
exit 1
