// How the engine runs the G-buffer fragment shader: the part given to lab 1 and the solution
// alike (each includes it at its end). A triangle's run of pixels, interpolated with the
// rasterizer's formula, shaded one or W pixels at a time and stored as the G-buffer stores it;
// and the instantiations for this object's lane types.
namespace tessera::shaders {

namespace {

// The albedo as GL_SRGB8_ALPHA8 stores it: sRGB-encoded colour, linear alpha, 8 bits each.
template <class Float>
vec4<IntOf<Float>> encode_albedo(const vec4<Float>& a) {
    return {unorm8(linear_to_srgb(a.x)), unorm8(linear_to_srgb(a.y)), unorm8(linear_to_srgb(a.z)), unorm8(a.w)};
}

template <class Float>
void store_fragment(const GBufferTargets& t, const Invocation<Float>& inv, const GBufferFragmentOut<Float>& o,
                    const vec4<IntOf<Float>>* albedo_codes = nullptr) {
    if (t.position) store(*t.position, inv, vec4<Float>{o.view_position.x, o.view_position.y, o.view_position.z, Float{} + 1.0f});
    if (t.normal) store(*t.normal, inv, o.view_normal);
    if (t.albedo) store(*t.albedo, inv, albedo_codes ? *albedo_codes : encode_albedo(o.albedo));
    if (t.emissive) store(*t.emissive, inv, o.emissive);
    if (t.occlusion) store(*t.occlusion, inv, o.occlusion);
    if (t.material) store(*t.material, inv, o.material);
}

// Varying `slot` + c of the run's pixels, interpolated from the corners with the pixels'
// weights w (loaded once per invocation).
template <class Float>
Float varying(const GBufferRun& r, int slot, int c, const Float (&w)[3]) {
    const float* v = r.corners + slot + c;
    return interpolate(w[0], w[1], w[2], v[0], v[r.stride], v[2 * r.stride]);
}

// Its derivative along x or y (dq: the triangle's dq_dx or dq_dy), at value v.
template <class Float>
Float derivative(const GBufferRun& r, int slot, int c, const Float (&w)[3], const float (&dq)[3], Float v) {
    const float* k = r.corners + slot + c;
    return interpolate_derivative(w[0], w[1], w[2], dq, r.gradients.clip_w, k[0], k[r.stride], k[2 * r.stride], v);
}

}  // namespace

// A GPU runs such a shader before the depth write (no early-Z); here it runs once more for
// the pixel's final owner in the shading phase, as the visibility buffer shades every owner.
TESSERA_SCALAR_ONLY(bool gbuffer_covers(const GBufferFragmentIn<float>& in, const GBufferUniforms& u) {
    return gbuffer_fragment<float>(in, u).albedo.w >= u.alpha_cutoff;
})

TESSERA_SCALAR_ONLY(void gbuffer_store(const GBufferTargets& out, int x, int y, const GBufferFragmentOut<float>& o) {
    store_fragment<float>(out, Invocation<float>{x, y, 1, 1}, o);
})

// The run's pixels, W at a time (or one).
template <class Float>
inline void shade_run(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    constexpr int W = kWidth<Float>;
    // Without a texture or vertex colours the albedo is the material's base colour in every lane: its codes are
    // encoded once (the same function on the same value, so the same bits), and kept while
    // the runs are of the same colour.
    thread_local glm::vec4 encoded_colour{-1.0f};
    thread_local vec4<std::int32_t> codes{};
    vec4<IntOf<Float>> flat{};
    const bool flat_albedo = !u.base_color_texture && r.color0 < 0;
    if (flat_albedo) {
        if (u.base_color != encoded_colour)
            encoded_colour = u.base_color, codes = encode_albedo(vec4<float>{u.base_color.r, u.base_color.g, u.base_color.b, u.base_color.a});
        flat = {IntOf<Float>{} + codes.x, IntOf<Float>{} + codes.y, IntOf<Float>{} + codes.z, IntOf<Float>{} + codes.w};
    }
    for (int i = 0; i < r.count; i += W) {
        const int n = r.count - i < W ? r.count - i : W;
        Float w[3];
        for (int k = 0; k < 3; ++k) {
            if constexpr (kScalar<Float>) w[k] = r.w[k][i];
            else w[k] = simd::load_first<Float>(r.w[k] + i, n);
        }
        GBufferFragmentIn<Float> in;
        const auto v3 = [&](int slot, const glm::vec3& otherwise) {
            return slot < 0 ? vec3<Float>(otherwise) : vec3<Float>{varying(r, slot, 0, w), varying(r, slot, 1, w), varying(r, slot, 2, w)};
        };
        in.view_position = v3(r.position, glm::vec3(0.0f));
        in.view_normal = v3(r.normal, glm::vec3(0.0f, 0.0f, 1.0f));
        in.uv = in.uv_dx = in.uv_dy = vec2<Float>{Float{} + 0.0f, Float{} + 0.0f};
        if (r.uv >= 0 && u.textured()) {
            in.uv = {varying(r, r.uv, 0, w), varying(r, r.uv, 1, w)};
            in.uv_dx = {derivative(r, r.uv, 0, w, r.gradients.dq_dx, in.uv.x), derivative(r, r.uv, 1, w, r.gradients.dq_dx, in.uv.y)};
            in.uv_dy = {derivative(r, r.uv, 0, w, r.gradients.dq_dy, in.uv.x), derivative(r, r.uv, 1, w, r.gradients.dq_dy, in.uv.y)};
        }
        if (r.color0 >= 0)
            in.color0 = {varying(r, r.color0, 0, w), varying(r, r.color0, 1, w), varying(r, r.color0, 2, w), varying(r, r.color0, 3, w)};
        if (r.tangent >= 0 && u.normal_texture)
            in.view_tangent = {varying(r, r.tangent, 0, w), varying(r, r.tangent, 1, w), varying(r, r.tangent, 2, w), varying(r, r.tangent, 3, w)};
        in.front_facing = r.front_facing;
        Invocation<Float> inv;
        inv.i0 = r.x + i, inv.j = r.y, inv.count = n;
        store_fragment(out, inv, gbuffer_fragment(in, u), flat_albedo ? &flat : nullptr);
    }
}

// On lanes, a draw that binds no texture runs the same shader compiled knowing that, as a
// GPU driver compiles a shader once per set of bound resources: in that copy the texture
// paths fold away, and nothing keeps the shader's input and output in memory (at 720p on 1
// thread the Cornell box's G-buffer took 0.92x as long: docs/performance.md, step 24).
// `flatten` inlines the shader into both copies.
template <class Float>
[[gnu::flatten]] void shade_run_lanes(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    if (u.textured()) shade_run<Float>(r, u, out);
    else shade_run<Float>(r, u.without_textures(), out);
}

template <class Float>
void gbuffer_run(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    if constexpr (kScalar<Float>) shade_run<Float>(r, u, out);
    else shade_run_lanes<Float>(r, u, out);
}
TESSERA_SHADER_ENTRY(gbuffer_run, const GBufferRun&, const GBufferUniforms&, const GBufferTargets&)

}  // namespace tessera::shaders
