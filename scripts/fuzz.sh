#!/usr/bin/env bash
# Builds the libFuzzer harness (the `fuzz` preset: clang 14, libFuzzer, ASan + UBSan) and runs
# it over the seed corpus: every scene in tests/scenes/ and every malformed input of the CLI
# tests, then SECONDS of new inputs (0, the default: the seeds only, which is what CI runs).
# Installs clang and its runtime libraries if they are missing.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-0}
scripts/install-deps.sh clang libclang-rt-14-dev
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target tessera_fuzz
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp tests/scenes/*.gltf tests/cli/bad/* tests/reliability/fuzz_regressions/* "$corpus/"
runs=()
[[ $seconds -gt 0 ]] || runs=(-runs=0)
# OpenImageIO's one known leak on truncated PNGs (tests/lsan.supp says why).
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp
build/fuzz/tests/tessera_fuzz "${runs[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 "$corpus"
echo "fuzz: $(ls "$corpus" | wc -l) inputs, no crash, leak or timeout"
