#!/usr/bin/env bash
# Installs what is missing, builds (Release, warnings as errors) and runs the whole test
# suite with CTest.  Pass a preset name (debug, asan, tsan) to test another build.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
scripts/install-deps.sh
cmake --preset "$preset" -DTESSERA_BUILD_TESTS=ON >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
