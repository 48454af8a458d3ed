#!/usr/bin/env bash
# The main job: install what is missing, build Release, and render the built-in Cornell box
# at 1280x720 through every stage into out/cornell/.  Extra arguments go to `tessera render`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release -DTESSERA_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release
./build/release/engine/tessera render cornell --width 1280 --height 720 --out out/cornell "$@"
echo "Open out/cornell/final.png; docs/pipeline.md explains every image."
