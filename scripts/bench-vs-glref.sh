#!/usr/bin/env bash
# Tessera against Mesa's llvmpipe (../shared/tools/glref) on the same work, interleaved in one
# run as docs/performance.md asks: for each configuration, ROUNDS alternations of
# `tessera bench --json` and glref, each reporting per-pass medians over its frames; prints a
# markdown table of the medians over rounds and their ratio, the 1 -> 2 thread scaling and the
# memory against the frame's buffers. Needs python3 and ../shared.
# BENCH_FRAMES (default 10) frames are timed per run, after 2 warm-up, by both renderers.
#   scripts/bench-vs-glref.sh [ROUNDS] [--splice docs/performance.md]
# With --splice, the tables (side by side, thread scaling, memory, and `tessera growth`'s, whose
# charts go to docs/images/growth) replace what lies between the <!-- bench:NAME --> and
# <!-- /bench:NAME --> markers of that file. BENCH_GROWTH=0 leaves out the growth study.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
splice=""
if [[ "${2:-}" == "--splice" ]]; then splice=$(realpath "${3:?--splice needs a file}"); fi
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
# The 5 M-triangle instanced scene and the textured city, generated here (no downloads).
python3 scripts/make-bench-scenes.py "$work/scenes"
instances=$(realpath "$work/scenes/instances_5m.gltf")
city=$(realpath "$work/scenes/city.gltf")
out=$(mktemp -d)
frames=${BENCH_FRAMES:-10}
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
  "instances-720p-16-t2 $instances 1280 720 16 2"
  "instances-720p-16-t1 $instances 1280 720 16 1"
  "city-720p-16-t2 $city 1280 720 16 2"
  "city-720p-16-t1 $city 1280 720 16 1"
)
# BENCH_ONLY=PATTERN keeps the configurations whose name contains it (e.g. cornell-720p).
if [[ -n "${BENCH_ONLY:-}" ]]; then
  kept=()
  for c in "${configs[@]}"; do [[ "${c%% *}" == *"$BENCH_ONLY"* ]] && kept+=("$c"); done
  configs=("${kept[@]}")
fi
# How evenly the CPUs run: the 1 M-triangle G-buffer on 1 thread, pinned to each CPU in turn
# (the first four), before every round and after the last. A shared host's vCPUs do not
# always run alike (docs/performance.md, "The machine"); with one 1.3x slower than the other,
# no program scales past 1 + 1/1.3 = 1.77x on two, so the scaling table gives the balance it
# was measured under.
balance() {
  local cpus=$(( $(nproc) < 4 ? $(nproc) : 4 )) c
  for ((c = 0; c < cpus; ++c)); do
    taskset -c "$c" "$tessera" bench spheres_grid --width 1280 --height 720 --threads 1 --frames 5 --warmup 1 --no-ssao --json \
      >"$out/balance.$1.cpu$c.json"
  done
}
for ((r = 0; r < rounds; ++r)); do
  balance "$r"
  for c in "${configs[@]}"; do
    read -r name scene w h n t <<<"$c"
    "$tessera" bench "$scene" --width "$w" --height "$h" --ssao-samples "$n" --threads "$t" --frames "$frames" --warmup 2 --json \
      >"$out/$name.tessera.$r.json"
    # glibc never trims its heap, for llvmpipe as for Tessera (core/allocator.cpp): without it
    # llvmpipe's 1 M-triangle G-buffer is bimodal, re-faulting its bin memory in some frames
    # (glref's README and RESULTS.md).
    GLIBC_TUNABLES=glibc.malloc.trim_threshold=4294967295 LP_NUM_THREADS=$t "$work/build/glref" --scene "$scene" --width "$w" --height "$h" --samples "$n" --frames "$frames" --warmup 2 \
      --prewarm 2 >"$out/$name.glref.$r.jsonl" 2>/dev/null
    echo "round $r: $name" >&2
  done
done
balance "$rounds"
# How the cost grows with the triangles and the pixels (docs/performance.md, "Cost against
# work"): Tessera alone, on the sphere grid's sizes and the Cornell box's resolutions.
growth_md="$out/growth.md"
: >"$growth_md"
if [[ "${BENCH_GROWTH:-1}" != 0 ]]; then
  "$tessera" growth --frames 10 --warmup 3 --out docs/images/growth >"$growth_md"
fi
python3 - "$out" "$rounds" "$splice" "${configs[@]}" <<'PY'
import json, re, statistics, sys
out, rounds, splice, configs = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
med = statistics.median
# "other": what Tessera's frame spends outside its passes (the frame's wall time, as glref's
# frame is, less the passes' sum).
PASSES = ("gbuffer", "ssao", "blur", "lighting", "composite", "other", "frame")

def label(name):  # cornell-720p-16-t2 -> Cornell 1280x720, SSAO-16, 2 threads
    scene, res, n, t = name.split("-")
    size = {"720p": "1280×720", "1080p": "1920×1080"}[res]
    threads = int(t[1:])
    what = {"cornell": "Cornell", "spheres": "spheres_grid (1 M triangles)", "instances": "instances_5m (5 M triangles, 15 625 instances)",
            "city": "city (1.2 M triangles, textured)"}[scene]
    return f"{what} {size}, SSAO-{n}, {threads} thread{'s' if threads > 1 else ''}"

runs = {}
for c in configs:
    name = c.split()[0]
    tess, gl = {}, {}
    for r in range(rounds):
        t = json.load(open(f"{out}/{name}.tessera.{r}.json"))
        for p in t["passes"]:
            tess.setdefault(p["name"], []).append(p["median_ms"])
        tess.setdefault("frame", []).append(t["frame"]["median_ms"])
        for k in ("peak_rss_bytes", "peak_private_bytes", "buffer_bytes"):
            tess.setdefault(k, []).append(t[k] / 2**20)
        for line in open(f"{out}/{name}.glref.{r}.jsonl"):
            j = json.loads(line)
            if j.get("type") != "pass": continue
            if j["method"] == "wall_glfinish" and j["pass"] in ("gbuffer", "ssao", "blur", "lighting"):
                gl.setdefault(j["pass"], []).append(j["median_ms"])
            if j["method"] == "wall_single_glfinish" and j["pass"] == "frame":
                gl.setdefault("frame", []).append(j["median_ms"])
    runs[name] = (tess, gl)

table = ["| configuration | pass | Tessera ms | llvmpipe ms | ratio (min–max over rounds) |", "|---|---|---|---|---|"]
for name, (tess, gl) in runs.items():
    first = True
    for p in PASSES:
        if p not in tess: continue
        tm = med(tess[p])
        cfg = label(name) if first else ""
        first = False
        cell = f"**{p}**" if p == "frame" else p
        if p in gl:
            gm = med(gl[p])
            ratios = [a / b for a, b in zip(tess[p], gl[p])]
            ratio = f"{tm / gm:.2f}× ({min(ratios):.2f}–{max(ratios):.2f})"
            table.append(f"| {cfg} | {cell} | {tm:.2f} | {gm:.2f} | {'**' + ratio + '**' if p == 'frame' else ratio} |")
        else:
            table.append(f"| {cfg} | {cell} | {tm:.2f} | — | {'(outside the passes)' if p == 'other' else '(no llvmpipe pass)'} |")

# The scaling of a pass is the median over rounds of each round's ratio: a round runs 1 and 2
# threads minutes apart at most, so a change in the machine between rounds (a shared host's
# CPUs do not always run alike: docs/performance.md, "The machine") moves both sides of a ratio.
def speedup(one, two):
    ratios = sorted(a / b for a, b in zip(one, two))
    cell = f"{med(ratios):.2f}×"
    return cell + f" ({ratios[0]:.2f}–{ratios[-1]:.2f})" if len(ratios) > 1 else cell

scaling = ["| configuration | " + " | ".join(PASSES) + " |", "|---" * (len(PASSES) + 1) + "|"]
for name in runs:
    if not name.endswith("-t2") or name[:-1] + "1" not in runs: continue
    one, two = runs[name[:-1] + "1"], runs[name]
    for who, k in (("Tessera", 0), ("llvmpipe", 1)):
        cells = [speedup(one[k][p], two[k][p]) if p in one[k] and p in two[k] else "—" for p in PASSES]
        scaling.append(f"| {label(name).rsplit(',', 1)[0]}, {who} | " + " | ".join(cells) + " |")
# Each probe's G-buffer median per CPU, and the slower CPU's over the faster's.
import glob
def balance(r):
    ms = [next(p["median_ms"] for p in json.load(open(f))["passes"] if p["name"] == "gbuffer")
          for f in sorted(glob.glob(f"{out}/balance.{r}.cpu*.json"))]
    return max(ms) / min(ms), ms
probes = [balance(r) for r in range(rounds + 1)]
scaling.append("")
scaling.append("CPU balance before each round and after the last (the 1 M-triangle G-buffer on 1 thread pinned to each CPU, "
               "the slower CPU's time over the faster's): " + ", ".join(f"{b:.2f}" for b, _ in probes) + ".")

memory = ["| configuration | frame buffers | peak private | ratio | peak resident | ratio |", "|---|---|---|---|---|---|"]
for name, (tess, _) in runs.items():
    b, priv, rss = med(tess["buffer_bytes"]), med(tess["peak_private_bytes"]), med(tess["peak_rss_bytes"])
    memory.append(f"| {label(name)} | {b:.1f} MiB | {priv:.1f} MiB | {priv / b:.2f}× | {rss:.1f} MiB | {rss / b:.2f}× |")

blocks = {"table": table, "scaling": scaling, "memory": memory}
growth = open(f"{out}/growth.md").read().strip()
if growth:  # the two studies' tables, without the command's header line
    blocks["growth"] = growth.split("\n", 2)[2].split("\n")
for k, rows in blocks.items():
    print("\n".join(rows) + "\n")
if splice:
    doc = open(splice).read()
    for k, rows in blocks.items():
        pattern = re.compile(rf"(<!-- bench:{k} -->\n).*?(<!-- /bench:{k} -->)", re.S)
        if not pattern.search(doc): sys.exit(f"{splice}: no <!-- bench:{k} --> ... <!-- /bench:{k} --> markers")
        doc = pattern.sub(lambda m: m.group(1) + "\n".join(rows) + "\n" + m.group(2), doc)
    open(splice + ".tmp", "w").write(doc)
    import os; os.replace(splice + ".tmp", splice)
    print(f"spliced into {splice}", file=sys.stderr)
PY
rm -rf "$out"
