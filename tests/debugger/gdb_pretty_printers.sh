#!/usr/bin/env bash
# gdb_pretty_printers.sh ROOT TESSERA: the recipe's gdb setup (scripts/gdb/tessera.gdb) stops in
# the SSAO shader for pixel (20, 25), and its pretty-printers show GLM vectors and matrices and
# the engine's images as a student reads them.
set -u
root=$1 tessera=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$root"
log=$(gdb -batch -nx -x scripts/gdb/tessera.gdb -ex 'set pagination off' -ex run -ex finish -ex step \
  -ex 'print in.position' -ex 'print u.projection' -ex 'print (*u.kernel)[0]' -ex 'print in.normal.at(20, 25)' -ex 'print inv' -ex 'next' -ex 'next' -ex 'print frag' -ex kill \
  --args "$tessera" render cornell --width 64 --height 36 --threads 0 --break-pixel "20,25:ssao" --out "$out" --quiet 2>&1)
echo "$log" | grep -E '^\$[0-9]+ ='
fail=0
grep -qE '^\$1 = Image<vec4> 64x36' <<<"$log" || { echo "FAIL: the position image is not shown as Image<vec4> 64x36"; fail=1; }
grep -qE '^\$2 = mat4\[\[' <<<"$log" || { echo "FAIL: the projection is not shown as a mat4's rows"; fail=1; }
grep -qE '^\$3 = vec3\(-?[0-9]' <<<"$log" || { echo "FAIL: a kernel sample is not shown as vec3(x, y, z)"; fail=1; }
grep -qE '^\$4 = .*vec3\(' <<<"$log" || { echo "FAIL: a normal read with .at(x, y) is not shown as vec3"; fail=1; }
grep -qE '^\$5 = pixel \(20, 25\)' <<<"$log" || { echo "FAIL: the shader's invocation is not shown as its pixel"; fail=1; }
grep -qE '^\$6 = vec4\(-?[0-9]' <<<"$log" || { echo "FAIL: the shader's own vec4 is not shown as vec4(x, y, z, w)"; fail=1; }
[[ $fail -eq 0 ]] && echo "PASS: pretty-printers loaded by the recipe"
exit $fail
