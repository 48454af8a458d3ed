#!/usr/bin/env bash
# Re-renders the golden images of tests/golden/scenes.txt. Without --write it only reports
# which stages differ from the committed images; with --write it replaces them.
# CI never runs this: updating golden images is a decision, made and committed by a person.
set -euo pipefail
cd "$(dirname "$0")/.."
write=0
[[ "${1:-}" == "--write" ]] && write=1
cmake --preset release >/dev/null
cmake --build --preset release --target tessera
bin=build/release/engine/tessera
stages=(albedo.png normal.exr position.exr depth.exr ssao.exr ssao_blur.exr lighting.exr final.png)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
changed=0
while read -r name scene width height; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  "$bin" render "$scene" --width "$width" --height "$height" --threads 2 --out "$tmp/$name" --quiet
  for s in "${stages[@]}"; do
    ref=tests/golden/$name/$s
    if [[ -f "$ref" ]] && "$bin" compare "$ref" "$tmp/$name/$s" >/dev/null; then continue; fi
    echo "changed: $name/$s"
    changed=1
    if [[ $write -eq 1 ]]; then mkdir -p "tests/golden/$name"; cp "$tmp/$name/$s" "$ref"; fi
  done
done < tests/golden/scenes.txt
if [[ $changed -eq 0 ]]; then echo "golden images are up to date"; elif [[ $write -eq 0 ]]; then echo "(nothing written; run with --write to replace them)"; fi
