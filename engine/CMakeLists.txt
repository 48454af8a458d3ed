# The engine: scene loading, the rasterizer, the pass graph, image I/O, the references.
# Compiled once as an object library, so a lab grader (labs/CMakeLists.txt) can link every
# object but the one file the lab replaces with the student's.
# The core library below the shaders and the engine alike: images, colour, errors, the thread
# pool. The shaders (shaders_cpp/) link it and nothing else of the engine, so there is no cycle.
add_library(tessera_core_objects OBJECT
  core/error.cpp
  core/debug_break.cpp
  core/color.cpp
  core/thread_pool.cpp
  core/allocator.cpp
  core/memory_ledger.cpp)
target_include_directories(tessera_core_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_core_objects PUBLIC glm::glm Threads::Threads PRIVATE tessera_warnings)
add_library(tessera_core STATIC $<TARGET_OBJECTS:tessera_core_objects>)
target_include_directories(tessera_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_core PUBLIC glm::glm Threads::Threads)

add_library(tessera_engine_objects OBJECT
  scene/scene.cpp
  scene/cornell.cpp
  scene/gltf_accessor.cpp
  scene/gltf_loader.cpp
  scene/gltf_document.cpp
  scene/gltf_images.cpp
  scene/mip_chain.cpp
  scene/tangents.cpp
  scene/textured_plane.cpp
  scene/sphere_grid.cpp
  scene/scene_source.cpp
  raster/clipper.cpp
  raster/corner_batch.cpp
  raster/setup.cpp
  raster/setup_batch.cpp
  raster/setup_list.cpp
  raster/binner.cpp
  raster/rasterizer.cpp
  pipeline/settings.cpp
  pipeline/frame_graph.cpp
  pipeline/renderer.cpp
  pipeline/frame_checks.cpp
  pipeline/view_lights.cpp
  pipeline/pass_uniforms.cpp
  pipeline/passes/geometry_stage.cpp
  pipeline/passes/draw_order.cpp
  pipeline/passes/gbuffer_pass.cpp
  pipeline/passes/ssao_kernel_pass.cpp
  pipeline/passes/ssao_pass.cpp
  simd/dispatch.cpp
  simd/kernels_sse2.cpp
  simd/kernels_avx2.cpp
  simd/kernels_avx512.cpp
  pipeline/passes/blur_pass.cpp
  pipeline/passes/lighting_pass.cpp
  pipeline/passes/blend_pass.cpp
  pipeline/passes/composite_pass.cpp
  io/atomic_file.cpp
  io/image_io.cpp
  io/buffer_views.cpp
  io/frame_writer.cpp
  io/frame_pictures.cpp
  io/compare.cpp
  io/viewer.cpp
  reference/ray_scene.cpp
  reference/reference_ao.cpp
  reference/visible_occluders.cpp
  reference/ao_estimator.cpp
  reference/path_tracer.cpp
  reference/reference_albedo.cpp
  reference/surface.cpp
  analysis/metrics.cpp
  analysis/image_difference.cpp
  analysis/chart.cpp
  analysis/sweep.cpp
  analysis/filter_sweep.cpp
  analysis/sweep_report.cpp
  analysis/pass_timing.cpp
  analysis/growth.cpp
  raster/coverage_rules.cpp
  debug/pixel_trace.cpp
  debug/fragment_history.cpp
  debug/trace_output.cpp)
# The vectorised fast paths (engine/simd/), one file per instruction set, picked at run time.
# Only x86-64 has the wider ones; elsewhere all three files build the portable 4-lane code.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(simd/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2" COMPILE_DEFINITIONS TESSERA_ISA=avx2)
  set_source_files_properties(simd/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq" COMPILE_DEFINITIONS TESSERA_ISA=avx512)
endif()
set(tessera_engine_deps glm::glm Threads::Threads TinyGLTF::TinyGLTF PkgConfig::OIIO nlohmann_json::nlohmann_json embree ZLIB::ZLIB)
target_include_directories(tessera_engine_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_engine_objects PUBLIC ${tessera_engine_deps} PRIVATE tessera_warnings)
set(tessera_engine_deps ${tessera_engine_deps} PARENT_SCOPE)

add_library(tessera_engine STATIC $<TARGET_OBJECTS:tessera_engine_objects>)
target_include_directories(tessera_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_engine PUBLIC tessera_shaders ${tessera_engine_deps})

# The options every rendering command shares (and the live viewer's controls iterate).
add_library(tessera_render_options STATIC cli/render_options.cpp)
target_link_libraries(tessera_render_options PUBLIC tessera_engine PRIVATE CLI11::CLI11 tessera_warnings)

# The live viewer's window-free parts: the render thread, the camera rig and lab mode's
# images (unit-tested).
add_library(tessera_live_core STATIC live/render_worker.cpp live/camera_rig.cpp live/lab_view.cpp)
target_link_libraries(tessera_live_core PUBLIC tessera_engine PRIVATE tessera_warnings)

# `tessera view`: its own part, built where SDL2, Dear ImGui and OpenGL are installed
# (Debian: libsdl2-dev, libimgui-dev with its SDL2 and OpenGL 3 back-ends compiled in).
pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL)
if(SDL2_FOUND AND IMGUI_FOUND AND OpenGL_FOUND)
  add_library(tessera_live STATIC live/window.cpp live/panels.cpp)
  target_link_libraries(tessera_live PUBLIC tessera_live_core tessera_render_options
                        PRIVATE PkgConfig::SDL2 PkgConfig::IMGUI OpenGL::GL tessera_warnings)
  set(TESSERA_LIVE_VIEW ON PARENT_SCOPE)
  set(TESSERA_LIVE_VIEW ON)
else()
  message(STATUS "SDL2, Dear ImGui or OpenGL not found: `tessera view` is not built (scripts/install-deps.sh installs them)")
endif()

add_library(tessera_cli STATIC
  cli/run.cpp
  cli/render_command.cpp
  cli/compare_command.cpp
  cli/reference_commands.cpp
  cli/sweep_command.cpp
  cli/trace_command.cpp
  cli/bench_command.cpp
  cli/growth_command.cpp
  cli/view_command.cpp)
target_link_libraries(tessera_cli PUBLIC tessera_engine tessera_render_options PRIVATE CLI11::CLI11 tessera_warnings)
if(TESSERA_LIVE_VIEW)
  target_link_libraries(tessera_cli PRIVATE tessera_live)
  target_compile_definitions(tessera_cli PRIVATE TESSERA_LIVE_VIEW)
endif()
# CLI11 2.1 is header-only and costs ~8 s of code generation per translation unit (its
# validators are objects with inline constructors); one unity source compiles it once.
set_target_properties(tessera_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
add_executable(tessera cli/main.cpp)
target_link_libraries(tessera PRIVATE tessera_cli tessera_warnings)
