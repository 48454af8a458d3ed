# Command-line behaviour: bad input gets a clear message naming the file or option, exit
# status 2, and leaves no output files; `compare` exits 0 / 1 / 2; the frame report shows
# what a frame left out.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

function(tessera_cli_test name status pattern outdir)
  add_test(NAME cli.${name} COMMAND ${expect} ${status} ${pattern} ${outdir} -- $<TARGET_FILE:tessera> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

tessera_cli_test(missing_scene 2 "nonexistent.gltf: no such file" ${cli_out}/missing render nonexistent.gltf --out ${cli_out}/missing)
tessera_cli_test(truncated_json 2 "truncated.gltf" ${cli_out}/truncated render ${bad}/truncated.gltf --out ${cli_out}/truncated)
tessera_cli_test(garbage_glb 2 "garbage.glb" ${cli_out}/garbage render ${bad}/garbage.glb --out ${cli_out}/garbage)
tessera_cli_test(index_out_of_range 2 "accessors[1]: index value 9" ${cli_out}/index render ${bad}/index_out_of_range.gltf --out ${cli_out}/index)
tessera_cli_test(missing_texture 2 "missing_texture.png" ${cli_out}/tex render ${bad}/missing_texture.gltf --out ${cli_out}/tex)
tessera_cli_test(missing_buffer 2 "missing_buffer.bin" ${cli_out}/buf render ${bad}/missing_buffer.gltf --out ${cli_out}/buf)
tessera_cli_test(buffer_too_short 2 "bufferViews[0].byteLength" ${cli_out}/short render ${bad}/buffer_too_short.gltf --out ${cli_out}/short)
tessera_cli_test(width_zero 2 "--width 0" ${cli_out}/w0 render cornell --width 0 --out ${cli_out}/w0)
tessera_cli_test(width_too_large 2 "--width 100000" ${cli_out}/wbig render cornell --width 100000 --out ${cli_out}/wbig)
tessera_cli_test(bad_kernel 2 "--ssao-kernel" ${cli_out}/kern render cornell --ssao-kernel cone --out ${cli_out}/kern)
tessera_cli_test(bad_camera 2 "--camera 4" ${cli_out}/cam render cornell --camera 4 --out ${cli_out}/cam)
tessera_cli_test(bad_output 2 "unknown output 'colour'" ${cli_out}/outs render cornell --outputs depth,colour --out ${cli_out}/outs)
tessera_cli_test(unwritable_out 2 "--out /proc/tessera" - render cornell --width 8 --height 8 --out /proc/tessera)

# A successful small render: every file written, and the report's shape.
tessera_cli_test(render_ok 0 "frame.json" - render cornell --width 64 --height 36 --threads 2 --out ${cli_out}/ok)
add_test(NAME cli.render_ok_report COMMAND sh -c
  "grep -q '\"name\": \"ssao\"' ${cli_out}/ok/frame.json && grep -q '\"triangles\"' ${cli_out}/ok/frame.json && grep -q '\"varyings\"' ${cli_out}/ok/frame.json && for f in albedo.png normal.exr normal.png position.exr position.png depth.exr depth.png ssao.exr ssao.png ssao_blur.exr ssao_blur.png lighting.exr lighting.png final.png frame.json; do test -s ${cli_out}/ok/$f || { echo missing $f; exit 1; }; done; ! ls -A ${cli_out}/ok | grep -q tmp")
set_tests_properties(cli.render_ok_report PROPERTIES DEPENDS cli.render_ok LABELS cli)

# --no-ssao: no SSAO pass and no AO buffer in frame.json.
tessera_cli_test(no_ssao 0 "ssao_kernel  skipped (--no-ssao)" - render cornell --width 48 --height 32 --no-ssao --out ${cli_out}/nossao)
add_test(NAME cli.no_ssao_report COMMAND sh -c
  "! grep -q -e '\"name\": \"ssao\"' -e '\"name\": \"ssao_blur\"' -e 'ssao.exr' ${cli_out}/nossao/frame.json && test ! -e ${cli_out}/nossao/ssao.exr && grep -q '\"pass\": \"ssao\"' ${cli_out}/nossao/frame.json")
set_tests_properties(cli.no_ssao_report PROPERTIES DEPENDS cli.no_ssao LABELS cli)

# compare: 0 on a match, 1 on a difference, 2 on unreadable or mismatched input.
tessera_cli_test(compare_same 0 "MATCH" - compare ${cli_out}/ok/final.png ${cli_out}/ok/final.png)
tessera_cli_test(compare_differ 1 "DIFFER" - compare ${cli_out}/ok/ssao.exr ${cli_out}/ok/ssao_blur.exr)
tessera_cli_test(compare_tolerated 0 "MATCH" - compare ${cli_out}/ok/ssao.exr ${cli_out}/ok/ssao_blur.exr --fail 1)
tessera_cli_test(compare_missing 2 "nope.png" - compare ${cli_out}/ok/final.png ${cli_out}/nope.png)
tessera_cli_test(compare_size 2 "differs" - compare ${cli_out}/ok/final.png ${cli_out}/nossao/final.png)
set_tests_properties(cli.compare_same cli.compare_differ cli.compare_tolerated cli.compare_missing PROPERTIES DEPENDS cli.render_ok)
set_tests_properties(cli.compare_size PROPERTIES DEPENDS "cli.render_ok;cli.no_ssao")

# Limits, estimated before anything is allocated.
tessera_cli_test(memory_budget 2 "more than the memory budget of 10 MiB" ${cli_out}/budget render cornell --memory-budget 10 --out ${cli_out}/budget)
tessera_cli_test(memory_default 2 "more than the memory budget" ${cli_out}/huge render cornell --width 16384 --height 16384 --memory-budget 4096 --out ${cli_out}/huge)
tessera_cli_test(threads_too_many 2 "--threads 1000" ${cli_out}/thr render cornell --threads 1000 --out ${cli_out}/thr)
tessera_cli_test(tile_too_small 2 "--tile 4" ${cli_out}/tile render cornell --tile 4 --out ${cli_out}/tile)
tessera_cli_test(tile_too_large 2 "height in [8, 1024], at most 1048576 pixels" ${cli_out}/tile2 render cornell --tile 4096x1024 --out ${cli_out}/tile2)
tessera_cli_test(tile_syntax 2 "--tile '64by8': expected WxH or N" ${cli_out}/tile3 render cornell --tile 64by8 --out ${cli_out}/tile3)

# SIGINT/SIGTERM during rendering and during writing leave no temporary or partial file.
add_test(NAME cli.interrupt COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt.sh $<TARGET_FILE:tessera> ${cli_out}/interrupt)
set_tests_properties(cli.interrupt PROPERTIES LABELS cli TIMEOUT 600)
tessera_cli_test(max_triangles 2 "32 triangles exceed the limit of 20 (--max-triangles)" ${cli_out}/tris render cornell --max-triangles 20 --out ${cli_out}/tris)
tessera_cli_test(break_pixel_outside 2 "--break-pixel 500,2: outside the 64x36 image" ${cli_out}/bp render cornell --width 64 --height 36 --break-pixel 500,2 --out ${cli_out}/bp)
tessera_cli_test(break_pixel_stage 2 "unknown stage 'shadow'" ${cli_out}/bp2 render cornell --width 64 --height 36 --break-pixel 5,2:shadow --out ${cli_out}/bp2)
tessera_cli_test(break_pixel_syntax 2 "expected X,Y or X,Y:STAGE" ${cli_out}/bp3 render cornell --break-pixel five --out ${cli_out}/bp3)
# Without a debugger attached, --break-pixel changes nothing in the image.
tessera_cli_test(break_pixel_runs 0 "frame.json" - render cornell --width 64 --height 36 --threads 2 --break-pixel 20,25 --out ${cli_out}/bp4)
add_test(NAME cli.break_pixel_same_image COMMAND tessera compare ${cli_out}/ok/final.png ${cli_out}/bp4/final.png --fail 0)
set_tests_properties(cli.break_pixel_same_image PROPERTIES DEPENDS "cli.render_ok;cli.break_pixel_runs" LABELS cli)

# The ray-traced references and the sweep (docs/error-vs-runtime.md), at tiny sizes.
tessera_cli_test(reference_ao_ok 0 "channels ao, ao_stderr" - reference-ao cornell --width 32 --height 24 --rays 8 --threads 2 --out ${cli_out}/ref/ao.exr)
tessera_cli_test(reference_ao_not_exr 2 "--out ${cli_out}/ref_bad/ao.png: must be an .exr file" ${cli_out}/ref_bad reference-ao cornell --rays 8 --out ${cli_out}/ref_bad/ao.png)
tessera_cli_test(reference_ao_rays 2 "--rays 0" ${cli_out}/ref_rays reference-ao cornell --rays 0 --out ${cli_out}/ref_rays/ao.exr)
tessera_cli_test(pathtrace_ok 0 "pathtrace: cornell, 32x24, 4 spp" - pathtrace cornell --width 32 --height 24 --spp 4 --threads 2 --out ${cli_out}/pt/cornell.exr)
tessera_cli_test(pathtrace_spp 2 "--spp 0" ${cli_out}/pt_bad pathtrace cornell --spp 0 --out ${cli_out}/pt_bad/x.exr)
tessera_cli_test(pathtrace_missing_scene 2 "nonexistent.gltf: no such file" ${cli_out}/pt_missing pathtrace nonexistent.gltf --out ${cli_out}/pt_missing/x.exr)
tessera_cli_test(sweep_missing_scene 2 "nonexistent.gltf: no such file" ${cli_out}/sweep_missing sweep nonexistent.gltf --out ${cli_out}/sweep_missing)
tessera_cli_test(sweep_tiny 0 "Pareto:" - sweep cornell --width 40 --height 30 --threads 2 --samples 4,16 --runs 5
                 --reference-rays 16 --converged-samples 64 --path-spp 1,4 --path-reference-spp 16 --out ${cli_out}/sweep)
add_test(NAME cli.sweep_tiny_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_sweep.sh ${cli_out}/sweep 18)
set_tests_properties(cli.sweep_tiny_outputs PROPERTIES DEPENDS cli.sweep_tiny LABELS cli)
# tessera filter-sweep: the texture-filtering table, small; an untextured scene is refused by name.
tessera_cli_test(filter_sweep_tiny 0 "anisotropic 16x" - filter-sweep plane --width 64 --height 36 --threads 2 --rays-per-axis 4 --runs 1
                 --out ${cli_out}/filters)
add_test(NAME cli.filter_sweep_tiny_outputs COMMAND sh -c
  "for f in filters.csv error_vs_time.svg error_vs_time.png truth.png horizon_strip.png report.md nearest.png trilinear_aniso16_error.png; do test -s ${cli_out}/filters/$f || { echo missing $f; exit 1; }; done; test $(wc -l < ${cli_out}/filters/filters.csv) -eq 8 || { echo 'filters.csv: not 7 rows'; exit 1; }")
set_tests_properties(cli.filter_sweep_tiny_outputs PROPERTIES DEPENDS cli.filter_sweep_tiny LABELS cli)
tessera_cli_test(filter_sweep_untextured 2 "cornell: no textured material" ${cli_out}/filters_bad filter-sweep cornell --out ${cli_out}/filters_bad)
tessera_cli_test(bad_anisotropy 2 "--anisotropy 32" ${cli_out}/aniso render plane --anisotropy 32 --out ${cli_out}/aniso)
tessera_cli_test(bad_texture_filter 2 "--texture-filter" ${cli_out}/tf render plane --texture-filter cubic --out ${cli_out}/tf)

# tessera trace: every SSAO sample of the pixel, in text and in JSON.
tessera_cli_test(trace_ok 0 "sample 15:" - trace cornell --width 64 --height 48 --pixel 20,40 --json ${cli_out}/trace.json)
add_test(NAME cli.trace_json COMMAND sh -c "test $(grep -cF '\"kernel\": [' ${cli_out}/trace.json) -eq 16 && grep -q '\"outcome\": \"passed\"' ${cli_out}/trace.json")
set_tests_properties(cli.trace_json PROPERTIES DEPENDS cli.trace_ok LABELS cli)
# --ao-apply all: the trace shows the AO multiplying the whole sum, and the shader agrees with it.
tessera_cli_test(trace_ao_apply_all 0 "x AO 0." - trace cornell --width 64 --height 48 --pixel 20,40 --ao-apply all)
tessera_cli_test(render_ao_apply_bad 2 "--ao-apply: direct not in {ambient,all}" - render cornell --ao-apply direct --out ${cli_out}/ao_apply_bad)
tessera_cli_test(trace_outside 2 "--pixel 64,2: outside the 64x48 image" - trace cornell --width 64 --height 48 --pixel 64,2)

# tessera bench: the JSON other tools read (docs/performance.md).
add_test(NAME cli.bench_json COMMAND sh -c
  "$<TARGET_FILE:tessera> bench cornell --width 64 --height 48 --threads 2 --frames 3 --warmup 1 --json > ${cli_out}/bench.json && for k in '\"name\": \"gbuffer\"' '\"name\": \"ssao\"' '\"name\": \"blur\"' '\"name\": \"lighting\"' '\"name\": \"composite\"' '\"median_ms\"' '\"min_ms\"' '\"max_ms\"' '\"frame\"' '\"triangles_per_s\"' '\"peak_rss_bytes\"' '\"peak_private_bytes\"' '\"buffer_bytes\"'; do grep -qF \"$k\" ${cli_out}/bench.json || { echo missing $k; exit 1; }; done")
set_tests_properties(cli.bench_json PROPERTIES LABELS cli)
tessera_cli_test(bench_frames 2 "--frames: must be in" - bench cornell --frames 0)
# tessera growth: both studies, tiny, with their files; a malformed size is refused by name.
tessera_cli_test(growth_tiny 0 "ns per pixel" - growth --grids 1,2 --sizes 32x18,64x36 --width 64 --height 36 --frames 1 --warmup 0
                 --out ${cli_out}/growth)
add_test(NAME cli.growth_tiny_outputs COMMAND sh -c
  "for f in growth_triangles.csv growth_triangles.svg growth_triangles.png growth_pixels.csv growth_pixels.svg growth_pixels.png; do test -s ${cli_out}/growth/$f || { echo missing $f; exit 1; }; done; grep -q '^spheres_grid:2,15904,' ${cli_out}/growth/growth_triangles.csv")
set_tests_properties(cli.growth_tiny_outputs PROPERTIES DEPENDS cli.growth_tiny LABELS cli)
tessera_cli_test(growth_bad_size 2 "--sizes 64by36: expected WIDTHxHEIGHT" ${cli_out}/growth_bad growth --sizes 64by36 --out ${cli_out}/growth_bad)
tessera_cli_test(growth_huge_size 2 "--sizes 99999x10: width and height must be in [1, 16384]" ${cli_out}/growth_bad growth --sizes 99999x10 --out ${cli_out}/growth_bad)
