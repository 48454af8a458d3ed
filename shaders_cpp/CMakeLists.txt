# The shaders: one file per pipeline stage, each written once over a lane type (docs/pipeline.md,
# "One source"). Every file is compiled for the base instruction set, which holds the scalar
# instantiation a student steps through and the 4-lane one; the files with lane entry points
# are compiled again for AVX2 (8 lanes) and AVX-512 (16 lanes), and the engine calls the
# widest this CPU runs (engine/simd/dispatch.hpp).
#
# Link order matters: the base objects come before the AVX2 and AVX-512 ones on every link
# line, so that of the weak copies of an inline function from glm or the standard library
# (emitted by every object that uses one), the linker keeps the base one, which every CPU
# runs. Our own inline code is kept apart per instruction set by name
# (engine/simd/isa_namespace.hpp).
set(tessera_shader_sources gbuffer.cpp texture.cpp brdf.cpp ssao_kernel.cpp ssao.cpp gtao.cpp ssao_raymarch.cpp ssao_upsample.cpp blur.cpp lighting.cpp composite.cpp)
# The shaders the engine also runs on lanes.
set(tessera_lane_shader_sources gbuffer.cpp ssao.cpp gtao.cpp ssao_raymarch.cpp ssao_upsample.cpp blur.cpp brdf.cpp lighting.cpp composite.cpp)
list(TRANSFORM tessera_lane_shader_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# Lab 6's coverage rules, which triangle setup runs on lanes (raster/setup_batch.hpp): the
# engine's objects hold its base compile, these lists its compiles per instruction set, and a
# lab grader swaps both for the student's file, as it does a shader's.
list(APPEND tessera_lane_shader_sources ${PROJECT_SOURCE_DIR}/engine/raster/coverage_rules.cpp)
set(tessera_lane_shader_sources ${tessera_lane_shader_sources} PARENT_SCOPE)

# The instruction sets with objects of their own, and their compile flags.
set(tessera_shader_isas)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(tessera_shader_isas avx2 avx512)
endif()
set(tessera_isa_flags_avx2 -mavx2)
set(tessera_isa_flags_avx512 -mavx512f -mavx512dq)
set(tessera_shader_isas ${tessera_shader_isas} PARENT_SCOPE)
set(tessera_isa_flags_avx2 ${tessera_isa_flags_avx2} PARENT_SCOPE)
set(tessera_isa_flags_avx512 ${tessera_isa_flags_avx512} PARENT_SCOPE)

# tessera_shader_isa_objects(PREFIX SOURCES...): an object library PREFIX_<isa> per
# instruction set, each compiling SOURCES with TESSERA_ISA=<isa> (labs/CMakeLists.txt uses it
# for a student's file).
function(tessera_shader_isa_objects prefix)
  foreach(isa IN LISTS tessera_shader_isas)
    add_library(${prefix}_${isa} OBJECT ${ARGN})
    target_compile_definitions(${prefix}_${isa} PRIVATE TESSERA_ISA=${isa})
    target_compile_options(${prefix}_${isa} PRIVATE ${tessera_isa_flags_${isa}})
    target_include_directories(${prefix}_${isa} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
    target_link_libraries(${prefix}_${isa} PUBLIC glm::glm PRIVATE tessera_warnings)
  endforeach()
endfunction()

add_library(tessera_shader_objects OBJECT ${tessera_shader_sources})
target_include_directories(tessera_shader_objects PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(tessera_shader_objects PUBLIC glm::glm PRIVATE tessera_warnings)
tessera_shader_isa_objects(tessera_shader_objects ${tessera_lane_shader_sources})

# The base archive first, then one per instruction set (see above for why the order).
add_library(tessera_shaders STATIC $<TARGET_OBJECTS:tessera_shader_objects>)
target_include_directories(tessera_shaders PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(tessera_shaders PUBLIC glm::glm)
foreach(isa IN LISTS tessera_shader_isas)
  add_library(tessera_shaders_${isa} STATIC $<TARGET_OBJECTS:tessera_shader_objects_${isa}>)
  target_link_libraries(tessera_shaders PUBLIC tessera_shaders_${isa})
endforeach()
# The core library last: the shaders use its colour tables and images, never the engine.
target_link_libraries(tessera_shaders PUBLIC tessera_core)
