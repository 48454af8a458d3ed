#!/usr/bin/env bash
# Renders every Khronos glTF sample model in a folder (default ../shared/assets/khronos, which a
# fresh clone does not have) through the whole pipeline, and copies each final image to
# docs/images/khronos/ for docs/khronos-samples.md. (Khronos' own screenshots stay with the
# models, in each one's screenshot/ folder: their licences are the models'.)
#   scripts/khronos-gallery.sh [KHRONOS_DIR]
# Each model is drawn from its own first camera, or the default camera, at 480x360 with the
# default settings (its lights, or the headlight; --brdf auto).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
dir=${1:-$root/../shared/assets/khronos}
[[ -d "$dir" ]] || { echo "khronos-gallery: $dir not found" >&2; exit 1; }
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tessera -j2 >/dev/null
tessera=build/release/engine/tessera
docs=docs/images/khronos
mkdir -p "$docs"
for model in "$dir"/*/; do
  name=$(basename "$model")
  gltf=$(ls "$model"glTF/*.gltf 2>/dev/null | head -n 1 || true)
  [[ -n "$gltf" ]] || continue
  out=out/khronos/$name
  "$tessera" render "$gltf" --width 480 --height 360 --outputs final --out "$out" --quiet
  cp "$out/final.png" "$docs/$name.png"
  echo "$name"
done
