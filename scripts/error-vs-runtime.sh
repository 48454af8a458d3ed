#!/usr/bin/env bash
# Regenerates the charts and tables of docs/error-vs-runtime.md: `tessera sweep` on the Cornell
# box, the procedural crevice and thin-geometry scenes, and two Khronos samples (Suzanne and
# DamagedHelmet, lit by glTF's metallic-roughness BRDF, from ../shared/assets/khronos when it is
# there, or the folder given as the last argument), at 320x240, and all five again at
# 1280x720; and `tessera filter-sweep` on the
# texture-filtering plane at 1280x720. Takes about 10 minutes on 2 cores;
# --filters runs only the texture-filtering table (under a minute), --khronos only the samples,
# --only NAME only one of the sweeps (cornell, crevices, thin, or one of them with _720p: a few
# minutes each).
#   scripts/error-vs-runtime.sh [--filters | --khronos | --only NAME] [KHRONOS_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target tessera -j2 >/dev/null
tessera=build/release/engine/tessera
filters_only=0 khronos_only=0 only=
if [[ ${1:-} == --filters ]]; then filters_only=1; shift; fi
if [[ ${1:-} == --only ]]; then only=${2:?--only NAME}; shift 2; fi
if [[ ${1:-} == --khronos ]]; then khronos_only=1; shift; fi
khronos=${1:-$root/../shared/assets/khronos}
suzanne=$khronos/Suzanne/glTF/Suzanne.gltf
helmet=$khronos/DamagedHelmet/glTF/DamagedHelmet.gltf
docs=docs/images/error-vs-runtime
small=(--width 320 --height 240 --reference-rays 512 --path-spp 1,2,4,8,16,32,64 --path-reference-spp 1024)
# At 1280x720, what a user renders by default: fewer rays (the ground truth's error is still
# below 0.01 per pixel on average) so that it takes minutes, not an hour.
large=(--width 1280 --height 720 --reference-rays 256 --path-spp 1,4,16 --path-reference-spp 256)
common=(--threads 2 --runs 5)

run() {  # NAME SCENE [extra options, the size among them]
  local name=$1 scene=$2
  shift 2
  local out=out/sweep/$name
  "$tessera" sweep "$scene" --out "$out" "${common[@]}" "$@"
  mkdir -p "$docs/$name"
  for f in sweep.csv report.md error_vs_time.svg error_vs_time.png realism_vs_time.svg realism_vs_time.png \
           ground_truth_ao.png pathtrace.png deferred_final.png final_error.png deferred_final_ao_all.png \
           final_error_ao_all.png deferred_final_no_ssao.png final_error_no_ssao.png; do
    cp "$out/$f" "$docs/$name/$f"
  done
}

# The texture-filtering table: every filter's albedo against 256 rays per pixel, at 1280x720,
# between <!-- filters:plane --> and <!-- /filters:plane --> in docs/error-vs-runtime.md.
filters() {
  local out=out/filters/plane
  "$tessera" filter-sweep plane --width 1280 --height 720 --rays-per-axis 16 --out "$out" "${common[@]}"
  mkdir -p "$docs/texture_filtering"
  cp "$out"/filters.csv "$out"/error_vs_time.svg "$out"/error_vs_time.png "$out"/horizon_strip.png "$docs/texture_filtering/"
  awk '/^\| filter \|/{t=1} t&&/^$/{exit} t' "$out/report.md" >"$out/table.md"
  awk -v table="$out/table.md" '
    $0 == "<!-- filters:plane -->" { print; while ((getline line < table) > 0) print line; skip = 1; next }
    $0 == "<!-- /filters:plane -->" { skip = 0 }
    !skip' docs/error-vs-runtime.md >"$out/doc.md" && mv "$out/doc.md" docs/error-vs-runtime.md
}
# The tables in docs/error-vs-runtime.md, between <!-- sweep:NAME --> and <!-- /sweep:NAME -->.
tables() {
  mkdir -p out/sweep
  for name in cornell crevices thin cornell_720p crevices_720p thin_720p suzanne_720p helmet_720p suzanne helmet; do
    [[ -f "$docs/$name/report.md" ]] || continue
    # The table, and the list of what the fronts show right below it.
    awk '/^\| configuration/{t=1} !t{next} /^$/{if (blank) exit; blank=1; print; next}
         blank && !/^- Pareto fronts/{exit} {print}' "$docs/$name/report.md" >out/sweep/table.md
    awk -v name="$name" -v table=out/sweep/table.md '
      $0 == "<!-- sweep:" name " -->" { print; while ((getline line < table) > 0) print line; skip = 1; next }
      $0 == "<!-- /sweep:" name " -->" { skip = 0 }
      !skip' docs/error-vs-runtime.md >out/sweep/doc.md && mv out/sweep/doc.md docs/error-vs-runtime.md
  done
}
khronos_samples() {
  if [[ -f "$suzanne" && -f "$helmet" ]]; then
    run suzanne "$suzanne" --ssao-radius 0.25 "${small[@]}"
    run helmet "$helmet" --ssao-radius 0.1 "${small[@]}"
    run suzanne_720p "$suzanne" --ssao-radius 0.25 "${large[@]}"
    run helmet_720p "$helmet" --ssao-radius 0.1 "${large[@]}"
  else
    echo "error-vs-runtime: the Khronos samples are not in $khronos; skipping them" >&2
  fi
}
if ((khronos_only)); then khronos_samples; tables; echo "wrote $docs/"; exit 0; fi
case $only in
  '') ;;
  cornell) run cornell cornell "${small[@]}" ;;
  crevices) run crevices tests/scenes/crevices.gltf "${small[@]}" ;;
  thin) run thin tests/scenes/thin.gltf "${small[@]}" ;;
  cornell_720p) run cornell_720p cornell "${large[@]}" ;;
  crevices_720p) run crevices_720p tests/scenes/crevices.gltf "${large[@]}" ;;
  thin_720p) run thin_720p tests/scenes/thin.gltf "${large[@]}" ;;
  *) echo "error-vs-runtime: --only $only: must be cornell, crevices, thin or one of them with _720p" >&2; exit 2 ;;
esac
if [[ -n $only ]]; then tables; echo "wrote $docs/$only/"; exit 0; fi
filters
if ((filters_only)); then echo "wrote $docs/texture_filtering/"; exit 0; fi

run cornell cornell "${small[@]}"
run crevices tests/scenes/crevices.gltf "${small[@]}"
run thin tests/scenes/thin.gltf "${small[@]}"
run cornell_720p cornell "${large[@]}"
run crevices_720p tests/scenes/crevices.gltf "${large[@]}"
run thin_720p tests/scenes/thin.gltf "${large[@]}"
khronos_samples
# The path tracer's own convergence, with the Cornell light quad as the area light (as the Mitsuba
# reference): RMS error of linear radiance against 4096 spp with another seed, per spp.
pt=out/sweep/pathtrace
mkdir -p "$pt"
"$tessera" pathtrace cornell --width 160 --height 120 --lights area --spp 4096 --out "$pt/ref.exr" >/dev/null
{
  echo "spp,ms,rms_error"
  for spp in 1 4 16 64 256; do
    ms=$("$tessera" pathtrace cornell --width 160 --height 120 --lights area --spp $spp --path-seed 2 --out "$pt/spp$spp.exr" |
         sed -n 's/.* spp, \([0-9.]*\) ms$/\1/p')
    rms=$("$tessera" compare "$pt/spp$spp.exr" "$pt/ref.exr" | sed -n 's/.*RMS error \([0-9.e+-]*\),.*/\1/p' || true)
    echo "$spp,$ms,$rms"
  done
} >"$docs/pathtrace_convergence.csv"
cat "$docs/pathtrace_convergence.csv"

# Beside Mitsuba 3's Cornell box (../shared/assets/cornell_references), where it is there.
mitsuba=$root/../shared/assets/cornell_references/mitsuba_cbox/reference_render/variants_cbox_rgb.jpg
if [[ -f "$mitsuba" ]] && command -v oiiotool >/dev/null; then
  "$tessera" pathtrace cornell --width 250 --height 250 --lights area --spp 256 --out "$pt/cbox.exr" >/dev/null
  oiiotool "$pt/cbox.png" "$mitsuba" --resize 250x250 --mosaic 2x1 -o "$docs/mitsuba_side_by_side.png"
fi

tables
echo "wrote $docs/"
