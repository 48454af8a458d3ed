find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tessera_unit_tests
  unit/test_gltf_loader.cpp
  unit/test_projection_clipping.cpp
  unit/test_rasterizer.cpp
  unit/test_raster_conformance.cpp
  unit/test_raster_watertight.cpp
  unit/test_ssao.cpp
  unit/test_pipeline.cpp)
target_link_libraries(tessera_unit_tests PRIVATE tessera_engine GTest::gtest_main nlohmann_json::nlohmann_json tessera_warnings)
target_compile_definitions(tessera_unit_tests PRIVATE TESSERA_TEST_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
gtest_discover_tests(tessera_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The extreme-case numerical stability suite (docs/numerics.md).
add_executable(tessera_numerics_tests
  numerics/test_numerics.cpp
  numerics/test_numerics_depth.cpp
  numerics/test_numerics_shading.cpp)
target_link_libraries(tessera_numerics_tests PRIVATE tessera_engine GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_numerics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS numerics)

include(cli/cli_tests.cmake)
include(golden/golden_tests.cmake)

# Micro-benchmarks (Google Benchmark): built with the tests, never run by ctest.
find_package(benchmark REQUIRED)
add_executable(tessera_benchmarks benchmarks/bench_pipeline.cpp)
target_link_libraries(tessera_benchmarks PRIVATE tessera_engine benchmark::benchmark tessera_warnings)
