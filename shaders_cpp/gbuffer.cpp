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
    // Tangents transform with the model-view itself (they lie in the surface, as edges do).
    out.varyings.view_tangent = glm::vec4(glm::mat3(u.model_view) * glm::vec3(in.tangent), in.tangent.w * u.handedness);
    return out;
}
#endif

// Normal mapping (glTF 3.9.3): the texture's tangent-space normal, 2 c - 1 with X and Y scaled,
// taken to view space by the TBN frame: the tangent made orthogonal to the interpolated normal
// n (Gram-Schmidt), the bitangent w cross(n, t). Where the tangent is parallel to n or zero
// (degenerate input) there is no frame, and n stays. n and in come by value: by reference they
// kept the caller's whole input and output in memory, textured or not (performance.md, step 23).
template <class Float>
vec3<Float> perturb_normal(const vec3<Float> n, const GBufferFragmentIn<Float> in, const GBufferUniforms& u) {
    const vec3<Float> t0 = in.view_tangent.xyz();
    const vec3<Float> t_perp = t0 - n * dot(n, t0);
    const Float t_len = length(t_perp);
    const vec3<Float> t = t_perp / t_len;
    const vec3<Float> b = cross(n, t) * in.view_tangent.w;
    const vec4<Float> c = sample(u.normal_texture, in.uv, in.uv_dx, in.uv_dy);
    const vec3<Float> tn{(c.x * 2.0f - 1.0f) * u.normal_scale, (c.y * 2.0f - 1.0f) * u.normal_scale, c.z * 2.0f - 1.0f};
    const vec3<Float> p = t * tn.x + b * tn.y + n * tn.z;
    const Float p_len = length(p);
    const MaskOf<Float> framed = (t_len > 1e-6f) & simd::is_finite(t_len) & (p_len > 1e-20f) & simd::is_finite(p_len);
    return select(framed, p / p_len, n);
}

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
    if (u.normal_texture) out.view_normal = perturb_normal(out.view_normal, in, u);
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
    // Metallic and roughness (glTF 3.9.2): the factors times the texture's B and G channels.
    out.material = {Float{} + u.metallic, Float{} + u.roughness};
    if (u.metallic_roughness_texture) {
        const vec4<Float> mr = sample(u.metallic_roughness_texture, in.uv, in.uv_dx, in.uv_dy);
        out.material = {out.material.x * mr.z, out.material.y * mr.y};
    }
    return out;
}
TESSERA_SCALAR_ONLY(template GBufferFragmentOut<float> gbuffer_fragment<float>(const GBufferFragmentIn<float>&, const GBufferUniforms&);)

}  // namespace tessera::shaders

#include "shaders_cpp/gbuffer_entry.inl"
