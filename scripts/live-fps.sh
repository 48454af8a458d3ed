#!/usr/bin/env bash
# Frames per second of the live window (`tessera view --continuous`) under Xvfb: each run
# renders FRAMES frames of SCENE at WxH with SSAO-16 and prints the rate between its first and
# last frame; the median of RUNS runs is the figure (docs/live-view.md).
#   scripts/live-fps.sh [SCENE] [W] [H] [THREADS] [FRAMES] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-cornell} w=${2:-1280} h=${3:-720} threads=${4:-2} frames=${5:-120} runs=${6:-5}
tessera=${TESSERA:-build/release/engine/tessera}
rates=()
for _ in $(seq "$runs"); do
  rate=$(xvfb-run -a -s "-screen 0 1920x1080x24" "$tessera" view "$scene" --width "$w" --height "$h" --threads "$threads" \
           --ssao-samples 16 --continuous --frames "$frames" --echo --out /tmp/tessera-live-fps |
         sed -n -E 's/^frames .*: ([0-9.]+) frames\/s$/\1/p')
  echo "run: $rate frames/s"
  rates+=("$rate")
done
printf '%s\n' "${rates[@]}" | sort -g | awk '{ v[NR] = $1 } END { printf "median: %s frames/s (%d runs of '"$frames"' frames, '"$scene"' %sx%s, '"$threads"' threads)\n", v[int((NR + 1) / 2)], NR, "'"$w"'", "'"$h"'" }'
