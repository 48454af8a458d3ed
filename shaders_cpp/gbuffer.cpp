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
    if (u.base_color_texture != nullptr) out.albedo = out.albedo * sample(*u.base_color_texture, in.uv);
    out.emissive = vec3<Float>(u.emissive);
    if (u.emissive_texture != nullptr) out.emissive = out.emissive * sample(*u.emissive_texture, in.uv).xyz();
    return out;
}
TESSERA_SCALAR_ONLY(template GBufferFragmentOut<float> gbuffer_fragment<float>(const GBufferFragmentIn<float>&, const GBufferUniforms&);)

namespace {

// What the G-buffer holds for a fragment's output, stored (the same for one pixel and lanes).
template <class Float>
void store_fragment(const GBufferTargets& t, const Invocation<Float>& inv, const GBufferFragmentOut<Float>& o) {
    if (t.position) store(*t.position, inv, vec4<Float>{o.view_position.x, o.view_position.y, o.view_position.z, Float{} + 1.0f});
    if (t.normal) store(*t.normal, inv, o.view_normal);
    if (t.albedo)
        store(*t.albedo, inv, vec4<IntOf<Float>>{unorm8(linear_to_srgb(o.albedo.x)), unorm8(linear_to_srgb(o.albedo.y)),
                                                 unorm8(linear_to_srgb(o.albedo.z)), unorm8(o.albedo.w)});
    if (t.emissive) store(*t.emissive, inv, o.emissive);
}

// Varying `slot` (its component c) of the run's pixels x .. x + W - 1, from its plane.
template <class Float>
Float varying(const GBufferRun& r, int slot, int c, int i, int n) {
    const float* p = r.varyings + static_cast<std::ptrdiff_t>(slot + c) * r.count + i;
    if constexpr (kScalar<Float>) return *p;
    else return simd::load_first<Float>(p, n);
}

}  // namespace

TESSERA_SCALAR_ONLY(void gbuffer_store(const GBufferTargets& out, int x, int y, const GBufferFragmentOut<float>& o) {
    store_fragment<float>(out, Invocation<float>{x, y, 1, 1}, o);
})

template <class Float>
void gbuffer_run(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    constexpr int W = kWidth<Float>;
    for (int i = 0; i < r.count; i += W) {
        const int n = r.count - i < W ? r.count - i : W;
        GBufferFragmentIn<Float> in;
        const auto v3 = [&](int slot, const glm::vec3& otherwise) {
            return slot < 0 ? vec3<Float>(otherwise) : vec3<Float>{varying<Float>(r, slot, 0, i, n), varying<Float>(r, slot, 1, i, n), varying<Float>(r, slot, 2, i, n)};
        };
        in.view_position = v3(r.position, glm::vec3(0.0f));
        in.view_normal = v3(r.normal, glm::vec3(0.0f, 0.0f, 1.0f));
        in.uv = r.uv < 0 ? vec2<Float>{Float{} + 0.0f, Float{} + 0.0f} : vec2<Float>{varying<Float>(r, r.uv, 0, i, n), varying<Float>(r, r.uv, 1, i, n)};
        in.front_facing = r.front_facing;
        Invocation<Float> inv;
        inv.i0 = r.x + i, inv.j = r.y, inv.count = n;
        store_fragment(out, inv, gbuffer_fragment(in, u));
    }
}
TESSERA_SHADER_ENTRY(gbuffer_run, const GBufferRun&, const GBufferUniforms&, const GBufferTargets&)

}  // namespace tessera::shaders
