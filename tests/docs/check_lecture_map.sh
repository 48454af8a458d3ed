#!/usr/bin/env bash
# check_lecture_map.sh ROOT: every `file:line` in docs/lecture-to-code.md still holds the code
# the table quotes for it.
set -u
root=$1
cd "$root"
fail=0 n=0
while IFS= read -r row; do
  ref=$(sed -n 's/.*\[`\([^`]*\):\([0-9]*\)`\].*/\1 \2/p' <<<"$row")
  [[ -z $ref ]] && continue
  read -r file line <<<"$ref"
  quoted=$(awk -F' \\| ' '{ print $4 }' <<<"$row" | sed 's/^`//; s/` |$//; s/\\|/|/g')
  actual=$(sed -n "${line}p" "$file")
  n=$((n + 1))
  if [[ "$actual" != *"$quoted"* ]]; then
    echo "FAIL: $file:$line reads"
    echo "    $actual"
    echo "  but docs/lecture-to-code.md quotes"
    echo "    $quoted"
    fail=1
  fi
done < <(grep '^| ' docs/lecture-to-code.md)
[[ $n -gt 20 ]] || { echo "FAIL: only $n references found"; fail=1; }
[[ $fail -eq 0 ]] && echo "lecture map OK: $n lines checked"
exit $fail
