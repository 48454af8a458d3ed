#pragma once
// Stage 1, the geometry pass: a vertex shader that takes a mesh vertex to clip space and to
// view space, and a fragment shader that writes the G-buffer (view-space position and
// normal, albedo, emission). View space is glTF's: right-handed, the camera looks down -Z.
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.hpp"

namespace tessera::shaders {

struct GBufferUniforms {
    glm::mat4 model_view{1.0f};
    glm::mat3 normal_matrix{1.0f};  // inverse transpose of model_view's upper 3x3
    glm::mat4 projection{1.0f};
    glm::vec4 base_color{1.0f};
    const Texture* base_color_texture = nullptr;  // nullptr: untextured
    glm::vec3 emissive{0.0f};
    const Texture* emissive_texture = nullptr;
    bool double_sided = false;
};

struct GBufferVertexInput {
    glm::vec3 position;  // object space
    glm::vec3 normal;
    glm::vec2 uv;        // (0, 0) when the mesh has no TEXCOORD_0
};

// What the rasterizer interpolates (perspective-correct) between the vertices.
struct GBufferVaryings {
    glm::vec3 view_position;
    glm::vec3 view_normal;
    glm::vec2 uv;
};

struct GBufferVertexOutput {
    glm::vec4 clip_position;
    GBufferVaryings varyings;
};

GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u);

struct GBufferFragmentInput {
    GBufferVaryings varyings;
    bool front_facing = true;
};

struct GBufferFragmentOutput {
    glm::vec3 view_position;
    glm::vec3 view_normal;  // unit length
    glm::vec4 albedo;       // linear
    glm::vec3 emissive;
};

GBufferFragmentOutput gbuffer_fragment(const GBufferFragmentInput& in, const GBufferUniforms& u);

}  // namespace tessera::shaders
