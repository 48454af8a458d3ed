find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tessera_unit_tests
  unit/test_gltf_loader.cpp
  unit/test_projection_clipping.cpp
  unit/test_rasterizer.cpp
  unit/test_raster_conformance.cpp
  unit/test_raster_watertight.cpp
  unit/test_ssao.cpp
  unit/test_ssao_wide.cpp
  unit/test_blur_wide.cpp
  unit/test_lighting_wide.cpp
  unit/test_composite_wide.cpp
  unit/test_shader_math.cpp
  unit/test_raster_wide.cpp
  unit/test_setup_batch.cpp
  unit/test_draw_order.cpp
  unit/test_gbuffer_wide.cpp
  unit/test_pipeline.cpp
  unit/test_reference.cpp
  unit/test_texture_filtering.cpp
  unit/test_materials_pbr.cpp
  unit/test_metrics.cpp
  unit/test_growth.cpp
  unit/test_ao_methods.cpp
  unit/test_trace.cpp
  unit/test_live_core.cpp
  unit/test_lab_view.cpp
  unit/test_thread_pool.cpp)
target_link_libraries(tessera_unit_tests PRIVATE tessera_engine tessera_live_core GTest::gtest_main nlohmann_json::nlohmann_json tessera_warnings)
target_compile_definitions(tessera_unit_tests PRIVATE TESSERA_TEST_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
gtest_discover_tests(tessera_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The memory estimate against what a frame allocates, counted by this program's own operator
# new (tests/memory/heap_counter.cpp), so it is a program of its own. It measures the Release
# build's heap: the sanitizer builds, whose allocators are their own, leave it out.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_executable(tessera_memory_tests memory/test_memory_bound.cpp memory/heap_counter.cpp)
  target_link_libraries(tessera_memory_tests PRIVATE tessera_engine GTest::gtest_main tessera_warnings)
  target_include_directories(tessera_memory_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/memory)
  target_compile_definitions(tessera_memory_tests PRIVATE TESSERA_TEST_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  # The large benchmark scenes (scripts/make-bench-scenes.py), generated once for the memory tests.
  add_test(NAME memory.make_bench_scenes COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/make-bench-scenes.py ${CMAKE_CURRENT_BINARY_DIR}/bench_scenes)
  set_tests_properties(memory.make_bench_scenes PROPERTIES FIXTURES_SETUP bench_scenes LABELS memory)
  target_compile_definitions(tessera_memory_tests PRIVATE TESSERA_BENCH_SCENES_DIR="${CMAKE_CURRENT_BINARY_DIR}/bench_scenes")
  gtest_discover_tests(tessera_memory_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS memory FIXTURES_REQUIRED bench_scenes)
endif()

# A student-style edit: shaders_cpp/ssao.cpp with one row of its output changed, built into a
# test in place of the real file (base and every instruction set's object, as a lab grader
# links a student's file), to show the edit renders on the lanes too.
file(READ ${PROJECT_SOURCE_DIR}/shaders_cpp/ssao.cpp tessera_ssao_source)
string(REPLACE "    return ao;\n" "    return inv.j == 17 ? Float{} + 0.25f : ao;  // the edit: one row\n" tessera_ssao_edited "${tessera_ssao_source}")
if(tessera_ssao_edited STREQUAL tessera_ssao_source)
  message(FATAL_ERROR "tests/CMakeLists.txt: the edit test no longer finds `return ao;` in shaders_cpp/ssao.cpp")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/edited/ssao.cpp CONTENT "${tessera_ssao_edited}" @ONLY)
set(edited_objects $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects>,EXCLUDE,/ssao\.cpp\.o$> $<TARGET_OBJECTS:tessera_core_objects>)
tessera_shader_isa_objects(tessera_edited_ssao ${CMAKE_CURRENT_BINARY_DIR}/edited/ssao.cpp)
foreach(isa IN LISTS tessera_shader_isas)
  list(APPEND edited_objects $<FILTER:$<TARGET_OBJECTS:tessera_shader_objects_${isa}>,EXCLUDE,/ssao\.cpp\.o$>
       $<TARGET_OBJECTS:tessera_edited_ssao_${isa}>)
endforeach()
add_executable(tessera_edit_tests edits/test_edited_ssao.cpp ${CMAKE_CURRENT_BINARY_DIR}/edited/ssao.cpp
  $<TARGET_OBJECTS:tessera_engine_objects> ${edited_objects})
target_include_directories(tessera_edit_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_edit_tests PRIVATE ${tessera_engine_deps} GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_edit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The extreme-case numerical stability suite (docs/numerics.md).
add_executable(tessera_numerics_tests
  numerics/test_numerics.cpp
  numerics/test_numerics_depth.cpp
  numerics/test_numerics_far_gltf.cpp
  numerics/test_numerics_shading.cpp)
target_link_libraries(tessera_numerics_tests PRIVATE tessera_engine GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_numerics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS numerics)

include(cli/cli_tests.cmake)
include(golden/golden_tests.cmake)

# Micro-benchmarks (Google Benchmark): built with the tests, never run by ctest.
find_package(benchmark REQUIRED)
add_executable(tessera_benchmarks benchmarks/bench_pipeline.cpp)
target_link_libraries(tessera_benchmarks PRIVATE tessera_engine benchmark::benchmark tessera_warnings)

# libFuzzer harness (the `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined).
if(TESSERA_FUZZ)
  add_executable(tessera_fuzz fuzz/fuzz_load_render.cpp)
  target_link_libraries(tessera_fuzz PRIVATE tessera_engine)
  target_link_options(tessera_fuzz PRIVATE -fsanitize=fuzzer)
endif()

# The malformed-input corpus: generated from tests/scenes/ at test time, then every file is run
# through `tessera render`'s code in a process of its own (tests/reliability/run_corpus.cpp): a clear error (exit 2, naming the
# file) or a render (exit 0), never a crash, a hang, runaway memory or a partial output.
add_executable(tessera_make_corpus reliability/make_corpus.cpp)
target_link_libraries(tessera_make_corpus PRIVATE nlohmann_json::nlohmann_json tessera_warnings)
# GCC 12 reports a false -Wrestrict on `"literal" + std::string` at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tessera_make_corpus PRIVATE -Wno-restrict)
endif()
add_executable(tessera_run_corpus reliability/run_corpus.cpp)
target_link_libraries(tessera_run_corpus PRIVATE tessera_cli tessera_warnings)
add_test(NAME reliability.make_corpus
  COMMAND tessera_make_corpus ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set_tests_properties(reliability.make_corpus PROPERTIES FIXTURES_SETUP corpus LABELS reliability)
add_test(NAME reliability.corpus
  COMMAND tessera_run_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus
          ${CMAKE_CURRENT_SOURCE_DIR}/reliability/fuzz_regressions ${CMAKE_CURRENT_BINARY_DIR}/corpus_out)
set_tests_properties(reliability.corpus PROPERTIES FIXTURES_REQUIRED corpus LABELS reliability TIMEOUT 1500)

# The valid-input corpus (glTF 2.0 conformance): one small valid asset per optional field or
# rule, generated at test time, each loaded and rendered in process and checked against what
# its manifest line says (tests/reliability/run_valid_corpus.cpp).
add_executable(tessera_make_valid_corpus reliability/make_valid_corpus.cpp reliability/valid_cases_geometry.cpp
  reliability/valid_cases_materials.cpp reliability/valid_cases_structure.cpp)
target_link_libraries(tessera_make_valid_corpus PRIVATE nlohmann_json::nlohmann_json glm::glm PkgConfig::OIIO tessera_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tessera_make_valid_corpus PRIVATE -Wno-restrict)
endif()
add_executable(tessera_valid_corpus_tests reliability/run_valid_corpus.cpp)
target_link_libraries(tessera_valid_corpus_tests PRIVATE tessera_engine GTest::gtest_main tessera_warnings)
add_test(NAME reliability.make_valid_corpus COMMAND tessera_make_valid_corpus ${CMAKE_CURRENT_BINARY_DIR}/valid_corpus)
set_tests_properties(reliability.make_valid_corpus PROPERTIES FIXTURES_SETUP valid_corpus LABELS reliability)
add_test(NAME reliability.valid_corpus COMMAND tessera_valid_corpus_tests)
set_tests_properties(reliability.valid_corpus PROPERTIES FIXTURES_REQUIRED valid_corpus LABELS reliability
  ENVIRONMENT TESSERA_VALID_CORPUS=${CMAKE_CURRENT_BINARY_DIR}/valid_corpus)

# The debugger recipe (docs/debugging.md), in gdb batch mode: needs a build with debug info
# and no optimisation, so it runs in the `debug` preset (`ctest --preset debug -L debugger`).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  foreach(case "ssao;ssao_fragment<float>;inv=" "gbuffer;gbuffer_fragment<float>;in=" "blur;blur_box4_fragment<float>;inv="
                "lighting;lighting_fragment<float>;in=" "composite;composite_fragment<float>;hdr=")
    list(GET case 0 stage)
    list(GET case 1 shader)
    list(GET case 2 args)
    add_test(NAME debugger.break_in_${stage}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/debugger/gdb_break_in_shader.sh $<TARGET_FILE:tessera> ${stage} ${shader} ${args})
    set_tests_properties(debugger.break_in_${stage} PROPERTIES LABELS debugger)
  endforeach()
  add_test(NAME debugger.pretty_printers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/debugger/gdb_pretty_printers.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:tessera>)
  set_tests_properties(debugger.pretty_printers PROPERTIES LABELS debugger)
endif()
include(labs/lab_tests.cmake)

# The stage viewer, clicked in headless Chromium (Debian's chromium, installed by
# scripts/install-deps.sh).
find_program(TESSERA_CHROMIUM NAMES chromium chromium-browser)
if(TESSERA_CHROMIUM)
  add_test(NAME viewer.click_shows_values
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/check_viewer.sh $<TARGET_FILE:tessera> ${TESSERA_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/viewer_out)
  set_tests_properties(viewer.click_shows_values PROPERTIES LABELS viewer TIMEOUT 300)
else()
  message(WARNING "chromium not found: the stage viewer's browser test is not registered (scripts/install-deps.sh installs it)")
endif()

# docs/lecture-to-code.md points at lines that still say what it quotes.
add_test(NAME docs.lecture_map COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_lecture_map.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.lecture_map PROPERTIES LABELS docs)

# `tessera view`, the live window, under Xvfb with xdotool's mouse and keys
# (tests/live/check_live_view.sh). Registered where the viewer is built and the X tools are
# installed (scripts/install-deps.sh installs xvfb, xauth and xdotool).
find_program(TESSERA_XVFB_RUN xvfb-run)
find_program(TESSERA_XDOTOOL xdotool)
if(TESSERA_LIVE_VIEW AND TESSERA_XVFB_RUN AND TESSERA_XDOTOOL)
  add_test(NAME live.window_equals_render
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live/check_live_view.sh $<TARGET_FILE:tessera> ${CMAKE_CURRENT_BINARY_DIR}/live_out)
  set_tests_properties(live.window_equals_render PROPERTIES LABELS live TIMEOUT 300)
  # Lab mode (tessera view --lab): the grade of lab 3's starter, yours / reference / difference.
  add_test(NAME live.lab_mode
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live/check_lab_view.sh $<TARGET_FILE:tessera> $<TARGET_FILE:lab03_ssao_grader>
            ${PROJECT_SOURCE_DIR}/labs ${CMAKE_CURRENT_BINARY_DIR}/lab_view_out)
  set_tests_properties(live.lab_mode PROPERTIES LABELS live TIMEOUT 300)
elseif(TESSERA_LIVE_VIEW)
  message(WARNING "xvfb-run or xdotool not found: the live window's test is not registered (scripts/install-deps.sh installs them)")
endif()
