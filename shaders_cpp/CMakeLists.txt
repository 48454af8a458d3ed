# The "shaders": one file per pipeline stage, plain scalar C++ that a student steps through.
add_library(tessera_shader_objects OBJECT
  gbuffer.cpp
  texture.cpp
  ssao_kernel.cpp
  ssao.cpp
  gtao.cpp
  blur.cpp
  lighting.cpp
  composite.cpp)
target_include_directories(tessera_shader_objects PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(tessera_shader_objects PUBLIC glm::glm PRIVATE tessera_warnings)
add_library(tessera_shaders STATIC $<TARGET_OBJECTS:tessera_shader_objects>)
target_include_directories(tessera_shaders PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(tessera_shaders PUBLIC glm::glm)
