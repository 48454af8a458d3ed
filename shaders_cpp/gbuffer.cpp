// Stage 1, the geometry pass: the vertex shader (one vertex at a time) and the fragment shader,
// one source for one pixel (Float = float) and for W pixels of a triangle's run at once.
#include "shaders_cpp/gbuffer.hpp"

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"
#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

// The vertex shader runs one vertex at a time, so only the base object (the one with the
// scalar instantiations) compiles it; the others hold only this file's lane instantiations.
#if TESSERA_ISA_IS_BASE
GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u) {
    GBufferVertexOutput out;
    const glm::vec4 view_position = u.model_view * glm::vec4(in.position, 1.0f);
    out.clip_position = u.projection * view_position;
    out.varyings.view_position = glm::vec3(view_position);
    // Normals transform with the inverse transpose, so non-uniform scale keeps them normal.
    out.varyings.view_normal = u.normal_matrix * in.normal;
    out.varyings.uv = in.uv;
    out.varyings.color0 = in.color0;
    return out;
}
#endif

template <class Float>
GBufferFragmentOut<Float> gbuffer_fragment(const GBufferFragmentIn<Float>& in, const GBufferUniforms& u) {
    GBufferFragmentOut<Float> out;
    out.view_position = in.view_position;
    // Interpolation shortens normals, so renormalise. A zero or NaN normal (bad input data)
    // falls back to one facing the camera rather than spreading NaN into SSAO and lighting.
    const vec3<Float> n = in.view_normal;
    const Float len = length(n);
    const MaskOf<Float> usable = (len > 1e-20f) & simd::is_finite(len);
    out.view_normal = select(usable, n / len, vec3<Float>(glm::vec3(0.0f, 0.0f, 1.0f)));
    // A double-sided material seen from behind shows its back: flip the normal (glTF 3.9.5).
    if (u.double_sided && !in.front_facing) out.view_normal = -out.view_normal;
    out.albedo = vec4<Float>{Float{} + u.base_color.r, Float{} + u.base_color.g, Float{} + u.base_color.b, Float{} + u.base_color.a};
    // glTF 3.9.2: the base colour is the factor times the texture, filtered over the pixel's footprint.
    if (u.base_color_texture) out.albedo = out.albedo * sample(u.base_color_texture, in.uv, in.uv_dx, in.uv_dy);
    out.albedo = out.albedo * in.color0;  // and times COLOR_0, where the mesh has it
    out.emissive = vec3<Float>(u.emissive);
    if (u.emissive_texture) out.emissive = out.emissive * sample(u.emissive_texture, in.uv, in.uv_dx, in.uv_dy).xyz();
    // Baked AO (glTF 3.9.4): 1 + strength (R - 1), so strength 0 leaves the surface unoccluded.
    if (u.occlusion_texture)
        out.occlusion = 1.0f + (sample(u.occlusion_texture, in.uv, in.uv_dx, in.uv_dy).x - 1.0f) * u.occlusion_strength;
    return out;
}
TESSERA_SCALAR_ONLY(template GBufferFragmentOut<float> gbuffer_fragment<float>(const GBufferFragmentIn<float>&, const GBufferUniforms&);)

}  // namespace tessera::shaders

#include "shaders_cpp/gbuffer_entry.inl"
