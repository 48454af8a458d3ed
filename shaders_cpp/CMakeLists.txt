# The "shaders": one file per pipeline stage, plain scalar C++ that a student steps through.
add_library(tessera_shaders STATIC
  gbuffer.cpp
  texture.cpp
  ssao_kernel.cpp
  ssao.cpp
  gtao.cpp
  blur.cpp
  lighting.cpp
  composite.cpp)
target_include_directories(tessera_shaders PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(tessera_shaders PUBLIC glm::glm PRIVATE tessera_warnings)
