#!/usr/bin/env bash
# Tessera against Mesa's llvmpipe (../shared/tools/glref) on the same work, interleaved in one
# run as docs/performance.md asks: for each configuration, ROUNDS alternations of
# `tessera bench --json` and glref, each reporting per-pass medians over its frames; prints a
# markdown table of the medians over rounds and their ratio. Needs python3 and ../shared.
#   scripts/bench-vs-glref.sh [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
glref_src=${GLREF_SRC:-../shared/tools/glref}
work=${GLREF_WORK:-/tmp/tessera-glref}
tessera=build/release/engine/tessera
if [[ ! -x "$work/build/glref" ]]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libegl-dev libopengl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 >/dev/null
  cmake -S "$glref_src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/build" -j2 >/dev/null
fi
cornell=$(realpath "$glref_src/scenes/cornell_box.gltf")
spheres=$(realpath "$glref_src/scenes/spheres_grid.gltf")
out=$(mktemp -d)
# name scene width height samples threads
configs=(
  "cornell-720p-16-t2 $cornell 1280 720 16 2"
  "cornell-720p-16-t1 $cornell 1280 720 16 1"
  "cornell-720p-64-t2 $cornell 1280 720 64 2"
  "cornell-720p-64-t1 $cornell 1280 720 64 1"
  "cornell-1080p-16-t2 $cornell 1920 1080 16 2"
  "cornell-1080p-16-t1 $cornell 1920 1080 16 1"
  "cornell-1080p-64-t2 $cornell 1920 1080 64 2"
  "cornell-1080p-64-t1 $cornell 1920 1080 64 1"
  "spheres-720p-16-t2 $spheres 1280 720 16 2"
  "spheres-720p-16-t1 $spheres 1280 720 16 1"
)
for ((r = 0; r < rounds; ++r)); do
  for c in "${configs[@]}"; do
    read -r name scene w h n t <<<"$c"
    "$tessera" bench "$scene" --width "$w" --height "$h" --ssao-samples "$n" --threads "$t" --frames 5 --warmup 2 --json \
      >"$out/$name.tessera.$r.json"
    LP_NUM_THREADS=$t "$work/build/glref" --scene "$scene" --width "$w" --height "$h" --samples "$n" --frames 5 --warmup 2 \
      --prewarm 2 >"$out/$name.glref.$r.jsonl" 2>/dev/null
    echo "round $r: $name" >&2
  done
done
python3 - "$out" "$rounds" "${configs[@]}" <<'PY'
import json, statistics, sys
out, rounds, configs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print("| configuration | pass | Tessera ms | llvmpipe ms | ratio (min-max over rounds) |")
print("|---|---|---|---|---|")
for c in configs:
    name = c.split()[0]
    tess, gl = {}, {}
    for r in range(rounds):
        t = json.load(open(f"{out}/{name}.tessera.{r}.json"))
        for p in t["passes"]:
            tess.setdefault(p["name"], []).append(p["median_ms"])
        tess.setdefault("frame", []).append(t["frame"]["median_ms"])
        tess.setdefault("peak_rss_mib", []).append(t["peak_rss_bytes"] / 2**20)
        for line in open(f"{out}/{name}.glref.{r}.jsonl"):
            j = json.loads(line)
            if j.get("type") != "pass": continue
            if j["method"] == "wall_glfinish" and j["pass"] in ("gbuffer", "ssao", "blur", "lighting"):
                gl.setdefault(j["pass"], []).append(j["median_ms"])
            if j["method"] == "wall_single_glfinish" and j["pass"] == "frame":
                gl.setdefault("frame", []).append(j["median_ms"])
    for p in ("gbuffer", "ssao", "blur", "lighting", "composite", "frame"):
        if p not in tess: continue
        tm = statistics.median(tess[p])
        if p in gl:
            gm = statistics.median(gl[p])
            ratios = [a / b for a, b in zip(tess[p], gl[p])]
            print(f"| {name} | {p} | {tm:.2f} | {gm:.2f} | {tm / gm:.2f}x ({min(ratios):.2f}-{max(ratios):.2f}) |")
        else:
            print(f"| {name} | {p} | {tm:.2f} | - | (llvmpipe has no separate {p} pass) |")
    print(f"| {name} | peak RSS | {statistics.median(tess['peak_rss_mib']):.0f} MiB | | |")
PY
rm -rf "$out"
