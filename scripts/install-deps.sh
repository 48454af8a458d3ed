#!/usr/bin/env bash
# Installs the Debian 12 packages Tessera builds with, if any are missing.
# Used by scripts/demo.sh and scripts/test.sh; safe to run again (it installs nothing twice).
#   scripts/install-deps.sh [EXTRA_PACKAGE...]
#   scripts/install-deps.sh --build-only     what building the engine and the labs' graders
#                                            needs, without the test tools (a student kit, a
#                                            Gradescope or GitHub Classroom grader)
#   scripts/install-deps.sh --viewer         the same and what `tessera view` needs (a student
#                                            kit's scripts/lab.sh view)
set -euo pipefail

build_packages=(
  cmake make g++ pkg-config zlib1g-dev
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenimageio-dev libcli11-dev libembree-dev fonts-dejavu-core
)
# `tessera view`, built where these are installed
viewer_packages=(libsdl2-dev libimgui-dev libgl-dev libgl1-mesa-dri)
if [[ ${1:-} == --build-only ]]; then
  packages=("${build_packages[@]}")
elif [[ ${1:-} == --viewer ]]; then
  packages=("${build_packages[@]}" "${viewer_packages[@]}")
else
  packages=(
    "${build_packages[@]}" git python3
    libgtest-dev libgmock-dev libbenchmark-dev
    gdb
    chromium
    "${viewer_packages[@]}" xvfb xauth xdotool  # the viewer's test runs under Xvfb
  )
  # Extra packages for one script only (scripts/fuzz.sh: clang and libFuzzer's runtime).
  packages+=("$@")
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
