#pragma once
// texture(sampler, uv) as in GLSL, for the fragment shader: wrap modes and nearest/bilinear
// filtering from the glTF sampler. No mipmaps yet, so minification aliases (docs/pipeline.md).
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.hpp"

namespace tessera::shaders {

glm::vec4 texture(const Texture& tex, glm::vec2 uv);

}  // namespace tessera::shaders
