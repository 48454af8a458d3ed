// Lab 1: the geometry pass. Edit this file only; see README.md in this folder.
#include "shaders_cpp/gbuffer.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u) {
    GBufferVertexOutput out;
    // Given: object space -> clip space, so the rasterizer has something to draw.
    out.clip_position = u.projection * u.model_view * glm::vec4(in.position, 1.0f);
    // TODO 1: the view-space position of the vertex (model_view takes object space to view space).
    out.varyings.view_position = glm::vec3(0.0f);
    // TODO 2: the view-space normal. Which matrix keeps normals perpendicular to the surface
    // when the model is scaled non-uniformly?
    out.varyings.view_normal = glm::vec3(0.0f, 0.0f, 1.0f);
    // TODO 3: pass the texture coordinates through.
    out.varyings.uv = glm::vec2(0.0f);
    return out;
}

GBufferFragmentOutput gbuffer_fragment(const GBufferFragmentInput& in, const GBufferUniforms& u) {
    GBufferFragmentOutput out;
    // TODO 4: the interpolated view-space position.
    out.view_position = glm::vec3(0.0f);
    // TODO 5: interpolation shortens normals: renormalise. Guard against a zero or NaN normal
    // (bad input data) by falling back to (0, 0, 1), the direction towards the camera.
    // TODO 6: a double-sided material seen from behind (!in.front_facing) shows its back:
    // flip the normal (glTF 2.0, section 3.9.5).
    out.view_normal = glm::vec3(0.0f, 0.0f, 1.0f);
    // TODO 7: the albedo is the base colour times the base colour texture, if there is one
    // (texture(*u.base_color_texture, uv)); the emission likewise with the emissive texture.
    out.albedo = u.base_color;
    out.emissive = u.emissive;
    (void)in;
    return out;
}

}  // namespace tessera::shaders
