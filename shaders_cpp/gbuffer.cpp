#include "shaders_cpp/gbuffer.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u) {
    GBufferVertexOutput out;
    const glm::vec4 view_position = u.model_view * glm::vec4(in.position, 1.0f);
    out.clip_position = u.projection * view_position;
    out.varyings.view_position = glm::vec3(view_position);
    // Normals transform with the inverse transpose, so non-uniform scale keeps them normal.
    out.varyings.view_normal = u.normal_matrix * in.normal;
    out.varyings.uv = in.uv;
    return out;
}

GBufferFragmentOutput gbuffer_fragment(const GBufferFragmentInput& in, const GBufferUniforms& u) {
    GBufferFragmentOutput out;
    out.view_position = in.varyings.view_position;
    // Interpolation shortens normals, so renormalise. A zero or NaN normal (bad input data)
    // falls back to one facing the camera rather than spreading NaN into SSAO and lighting.
    glm::vec3 n = in.varyings.view_normal;
    const float len = glm::length(n);
    n = (len > 1e-20f && std::isfinite(len)) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    // A double-sided material seen from behind shows its back: flip the normal (glTF 3.9.5).
    if (u.double_sided && !in.front_facing) n = -n;
    out.view_normal = n;
    out.albedo = u.base_color;
    if (u.base_color_texture != nullptr) out.albedo *= texture(*u.base_color_texture, in.varyings.uv);
    out.emissive = u.emissive;
    if (u.emissive_texture != nullptr) out.emissive *= glm::vec3(texture(*u.emissive_texture, in.varyings.uv));
    return out;
}

}  // namespace tessera::shaders
