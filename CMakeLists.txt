cmake_minimum_required(VERSION 3.25)
project(Tessera VERSION 0.1.0 LANGUAGES CXX)

# Tessera: a tile-based, multithreaded software rasterizer for teaching the deferred
# SSAO pipeline. See README.md and docs/pipeline.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A student kit (scripts/lab.sh kit) has labs/KIT and no tests/: it builds the labs' graders only.
if(EXISTS ${PROJECT_SOURCE_DIR}/labs/KIT OR NOT EXISTS ${PROJECT_SOURCE_DIR}/tests)
  set(tessera_tests_default OFF)
else()
  set(tessera_tests_default ON)
endif()
option(TESSERA_BUILD_TESTS "Build the test suite" ${tessera_tests_default})
option(TESSERA_WERROR "Treat warnings as errors" OFF)
option(TESSERA_FUZZ "Build the libFuzzer harness (clang only)" OFF)
# The graders' mutation tests (tests/labs/lab_tests.cmake): a grader per known mistake. Off in
# the sanitizer presets, where they would test the same grader code again at length.
option(TESSERA_LAB_MUTANTS "Build and run the graders' mutation tests" ON)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
# Embree 3 traces the rays of the ground-truth AO and the path tracer (engine/reference/).
find_package(embree 3 REQUIRED)
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4 as an include dir and fails
# without OpenCV, so OpenImageIO is found through its pkg-config file instead.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# No fused multiply-add contraction anywhere: a*b+c rounds twice, as written, whatever the
# compiler flags or CPU, so a shader's lane instantiations (compiled with -mavx2, -mavx512f)
# round exactly as its scalar one and an image does not change with -march.
add_compile_options(-ffp-contract=off)

add_library(tessera_warnings INTERFACE)
target_compile_options(tessera_warnings INTERFACE -Wall -Wextra -Wpedantic)
# A one-pixel shader's masks are bools, combined with & as the lane masks are (a lane needs
# both sides evaluated): Clang's advice to use && there does not apply.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(tessera_warnings INTERFACE -Wno-bitwise-instead-of-logical)
endif()
if(TESSERA_WERROR)
  target_compile_options(tessera_warnings INTERFACE -Werror)
endif()

add_subdirectory(shaders_cpp)
add_subdirectory(engine)
add_subdirectory(labs)

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
