#!/usr/bin/env bash
# Compares Tessera's G-buffer with the OpenGL reference (../shared/tools/glref, Mesa
# llvmpipe) for one glTF scene: coverage (which pixels are covered), view-space position and
# view-space normal. Not part of the test suite: it needs ../shared, which a user's machine
# does not have.
#   scripts/glref-compare.sh SCENE.gltf [WIDTH HEIGHT]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=$(realpath "$1"); width=${2:-320}; height=${3:-240}
glref_src=${GLREF_SRC:-../shared/tools/glref}
work=${GLREF_WORK:-/tmp/tessera-glref}
tessera=build/release/engine/tessera
mkdir -p "$work"
if [[ ! -x "$work/build/glref" ]]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libegl-dev libopengl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 >/dev/null
  cmake -S "$glref_src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/build" -j2 >/dev/null
fi
name=$(basename "$scene" | sed 's/\.[^.]*$//')
g=$work/$name/glref o=$work/$name/tessera t=$work/$name/cmp
rm -rf "$g" "$o" "$t"; mkdir -p "$g" "$t"
"$work/build/glref" --scene "$scene" --width "$width" --height "$height" --frames 1 --warmup 0 --prewarm 0 \
  --normal-format rgba32f --out "$g" >/dev/null 2>&1
"$tessera" render "$scene" --width "$width" --height "$height" --outputs position,normal,depth --out "$o" --quiet
# Coverage: glref's depth < 1 against Tessera's position alpha. PFM rows are bottom-to-top;
# OpenImageIO's PFM reader returns them top row first, as Tessera writes.
oiiotool "$g/depth.pfm" --subc 0.99999994 --clamp:min=0:max=1 --mulc 1e9 --clamp:min=0:max=1 --mulc -1 --addc 1 -o "$t/glref_coverage.exr"
oiiotool "$o/position.exr" --ch A -o "$t/coverage.exr"
oiiotool "$g/position_view.pfm" "$t/coverage.exr" --ch 0,0,0 --mul -o "$t/glref_position.exr"
oiiotool "$o/position.exr" --ch R,G,B -o "$t/position.exr"
oiiotool "$g/normal_view.pfm" "$t/coverage.exr" --ch 0,0,0 --mul -o "$t/glref_normal.exr"
echo "== $name ${width}x${height}"
echo -n "coverage: "; "$tessera" compare "$t/glref_coverage.exr" "$t/coverage.exr" --diff "$t/coverage_diff.png" || true
echo -n "position (m): "; "$tessera" compare "$t/glref_position.exr" "$t/position.exr" --fail 1e-4 || true
echo -n "normal: "; "$tessera" compare "$t/glref_normal.exr" "$o/normal.exr" --fail 1e-3 || true
