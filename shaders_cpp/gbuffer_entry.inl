// How the engine runs the G-buffer shaders: the part given to lab 1 and the solution alike
// (each includes it at its end). The vertex shader runs over chunks of a mesh's vertices in a
// loop compiled here, beside it. Each triangle's run of pixels is interpolated with the
// rasterizer's formula into a span's inputs; the span, runs of several triangles side by side,
// is shaded one or W pixels at a time and stored as the G-buffer stores it; and the
// instantiations for this object's lane types.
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

// The vertex stage's loop, here beside gbuffer_vertex so that the shader is inlined into it
// (flatten: GCC inlines a global function of its size only when told): called once per vertex
// from the engine, it returned its 20 floats through memory. The chunk's arrays are read
// once, as the compiler cannot keep them across the stores, which may alias any of them.
TESSERA_SCALAR_ONLY([[gnu::flatten]] void gbuffer_vertices(const Mesh& mesh, std::size_t first, std::size_t last, const GBufferUniforms& u,
                                          const GBufferSlots& slots, std::size_t stride, glm::vec4* clip, float* varyings) {
    const glm::vec3* const positions = mesh.positions.data();
    const glm::vec3* const normals = mesh.normals.data();
    const glm::vec2* const uv = mesh.uv0.empty() ? nullptr : mesh.uv0.data();
    const glm::vec4* const colors = mesh.colors0.empty() ? nullptr : mesh.colors0.data();
    const glm::vec4* const tangents = mesh.tangents.empty() ? nullptr : mesh.tangents.data();
    // The draw's uniforms, copied once: the outputs are floats, as the uniforms are, so the
    // compiler could not tell clip's and varyings' stores from the uniforms and loaded all of
    // them again for every vertex (the copy made the 1 M grid's G-buffer 0.96x).
    const GBufferUniforms uniforms = u;
    for (std::size_t i = first; i < last; ++i) {
        GBufferVertexInput in{positions[i], normals[i]};  // glTF's defaults where the mesh lacks an attribute
        if (uv) in.uv = uv[i];
        if (colors) in.color0 = colors[i];
        if (tangents) in.tangent = tangents[i];
        const GBufferVertexOutput o = gbuffer_vertex(in, uniforms);
        clip[i] = o.clip_position;
        pack_varyings(o.varyings, slots, varyings + i * stride);
    }
})

// A GPU runs such a shader before the depth write (no early-Z); here it runs once more for
// the pixel's final owner in the shading phase, as the visibility buffer shades every owner.
TESSERA_SCALAR_ONLY(bool gbuffer_covers(const GBufferFragmentIn<float>& in, const GBufferUniforms& u) {
    return gbuffer_fragment<float>(in, u).albedo.w >= u.alpha_cutoff;
})

TESSERA_SCALAR_ONLY(void gbuffer_store(const GBufferTargets& out, int x, int y, const GBufferFragmentOut<float>& o) {
    store_fragment<float>(out, Invocation<float>{x, y, 1, 1}, o);
})

namespace {

// Which inputs a draw's fragments read beyond position and normal: the UV and its derivatives
// only where the draw reads a texture, the tangent only where it maps normals. Both stages of
// a span ask this, so the inputs one writes are the ones the other reads.
struct SpanReads {
    bool uv, color0, tangent;
};
inline SpanReads span_reads(const GBufferSlots& s, const GBufferUniforms& u) {
    return {s.uv >= 0 && u.textured(), s.color0 >= 0, s.tangent >= 0 && static_cast<bool>(u.normal_texture)};
}

// A span input's values at pixels at .. at + n - 1.
template <class Float>
void put(float* to, int at, Float v, int n) {
    if constexpr (kScalar<Float>) to[at] = v;
    else simd::store_first(to + at, v, n);
}
template <class Float>
Float get(const float* from, int at, int n) {
    if constexpr (kScalar<Float>) return from[at];
    else return simd::load_first<Float>(from + at, n);
}

// The inputs of the run's pixels i .. i + n - 1: the rasterizer's interpolation of each input
// the draw reads, from the triangle's corners with the pixels' weights.
template <class Float>
GBufferFragmentIn<Float> run_inputs(const GBufferRun& r, const SpanReads& reads, int i, int n) {
    const Float w[3] = {get<Float>(r.w[0], i, n), get<Float>(r.w[1], i, n), get<Float>(r.w[2], i, n)};
    const GBufferSlots& s = r.slots;
    const auto v3 = [&](int slot, const glm::vec3& otherwise) {
        return slot < 0 ? vec3<Float>(otherwise) : vec3<Float>{varying(r, slot, 0, w), varying(r, slot, 1, w), varying(r, slot, 2, w)};
    };
    GBufferFragmentIn<Float> in;
    in.view_position = v3(s.position, glm::vec3(0.0f));
    in.view_normal = v3(s.normal, glm::vec3(0.0f, 0.0f, 1.0f));
    in.uv = in.uv_dx = in.uv_dy = vec2<Float>{Float{} + 0.0f, Float{} + 0.0f};
    if (reads.uv) {
        in.uv = {varying(r, s.uv, 0, w), varying(r, s.uv, 1, w)};
        in.uv_dx = {derivative(r, s.uv, 0, w, r.gradients.dq_dx, in.uv.x), derivative(r, s.uv, 1, w, r.gradients.dq_dx, in.uv.y)};
        in.uv_dy = {derivative(r, s.uv, 0, w, r.gradients.dq_dy, in.uv.x), derivative(r, s.uv, 1, w, r.gradients.dq_dy, in.uv.y)};
    }
    if (reads.color0) in.color0 = {varying(r, s.color0, 0, w), varying(r, s.color0, 1, w), varying(r, s.color0, 2, w), varying(r, s.color0, 3, w)};
    if (reads.tangent)
        in.view_tangent = {varying(r, s.tangent, 0, w), varying(r, s.tangent, 1, w), varying(r, s.tangent, 2, w), varying(r, s.tangent, 3, w)};
    return in;
}

// The inputs a span's arrays hold at its pixels i .. i + n - 1 (each run's, as run_inputs made them).
template <class Float>
GBufferFragmentIn<Float> span_inputs(const GBufferSpan& sp, const SpanReads& reads, int i, int n) {
    const GBufferSpanInputs& from = sp.inputs;
    const auto v = [&](const float* c) { return get<Float>(c, i, n); };
    const auto v3 = [&](bool read, float* const (&c)[3], const glm::vec3& otherwise) {
        return read ? vec3<Float>{v(c[0]), v(c[1]), v(c[2])} : vec3<Float>(otherwise);
    };
    GBufferFragmentIn<Float> in;
    in.view_position = v3(sp.slots.position >= 0, from.view_position, glm::vec3(0.0f));
    in.view_normal = v3(sp.slots.normal >= 0, from.view_normal, glm::vec3(0.0f, 0.0f, 1.0f));
    in.uv = in.uv_dx = in.uv_dy = vec2<Float>{Float{} + 0.0f, Float{} + 0.0f};
    if (reads.uv) in.uv = {v(from.uv[0]), v(from.uv[1])}, in.uv_dx = {v(from.uv_dx[0]), v(from.uv_dx[1])}, in.uv_dy = {v(from.uv_dy[0]), v(from.uv_dy[1])};
    if (reads.color0) in.color0 = {v(from.color0[0]), v(from.color0[1]), v(from.color0[2]), v(from.color0[3])};
    if (reads.tangent) in.view_tangent = {v(from.view_tangent[0]), v(from.view_tangent[1]), v(from.view_tangent[2]), v(from.view_tangent[3])};
    return in;
}

// Stores what span_inputs loads back: the inputs the draw reads, at pixels at .. at + n - 1.
template <class Float>
void store_inputs(const GBufferFragmentIn<Float>& in, const GBufferSlots& s, const SpanReads& reads, const GBufferSpanInputs& to, int at, int n) {
    const auto put2 = [&](float* const (&c)[2], const vec2<Float>& v) { put(c[0], at, v.x, n), put(c[1], at, v.y, n); };
    const auto put3 = [&](float* const (&c)[3], const vec3<Float>& v) { put(c[0], at, v.x, n), put(c[1], at, v.y, n), put(c[2], at, v.z, n); };
    const auto put4 = [&](float* const (&c)[4], const vec4<Float>& v) {
        put(c[0], at, v.x, n), put(c[1], at, v.y, n), put(c[2], at, v.z, n), put(c[3], at, v.w, n);
    };
    if (s.position >= 0) put3(to.view_position, in.view_position);
    if (s.normal >= 0) put3(to.view_normal, in.view_normal);
    if (reads.uv) put2(to.uv, in.uv), put2(to.uv_dx, in.uv_dx), put2(to.uv_dy, in.uv_dy);
    if (reads.color0) put4(to.color0, in.color0);
    if (reads.tangent) put4(to.view_tangent, in.view_tangent);
}

// Pixels x .. x + count - 1 of row y, W at a time (or one): the fragment shader on the inputs
// inputs_at(i, n) gives for pixels x + i .. x + i + n - 1, and the stores.
template <class Float, class Inputs>
void shade_pixels(int x, int y, int count, bool front_facing, const GBufferUniforms& u, const SpanReads& reads,
                  const GBufferTargets& out, const Inputs& inputs_at) {
    constexpr int W = kWidth<Float>;
    // Without a texture or vertex colours the albedo is the material's base colour in every lane: its codes are
    // encoded once (the same function on the same value, so the same bits), and kept while
    // the pixels are of the same colour.
    thread_local glm::vec4 encoded_colour{-1.0f};
    thread_local vec4<std::int32_t> codes{};
    vec4<IntOf<Float>> flat{};
    const bool flat_albedo = !u.base_color_texture && !reads.color0;
    if (flat_albedo) {
        if (u.base_color != encoded_colour)
            encoded_colour = u.base_color, codes = encode_albedo(vec4<float>{u.base_color.r, u.base_color.g, u.base_color.b, u.base_color.a});
        flat = {IntOf<Float>{} + codes.x, IntOf<Float>{} + codes.y, IntOf<Float>{} + codes.z, IntOf<Float>{} + codes.w};
    }
    for (int i = 0; i < count; i += W) {
        const int n = count - i < W ? count - i : W;
        GBufferFragmentIn<Float> in = inputs_at(i, n);
        in.front_facing = front_facing;
        Invocation<Float> inv;
        inv.i0 = x + i, inv.j = y, inv.count = n;
        store_fragment(out, inv, gbuffer_fragment(in, u), flat_albedo ? &flat : nullptr);
    }
}

// A run shaded as it is interpolated (a span of one run), and a span from its arrays.
template <class Float>
void shade_run(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    const SpanReads reads = span_reads(r.slots, u);
    shade_pixels<Float>(r.x, r.y, r.count, r.front_facing, u, reads, out, [&](int i, int n) { return run_inputs<Float>(r, reads, i, n); });
}
template <class Float>
void shade_span(const GBufferSpan& sp, const GBufferUniforms& u, const GBufferTargets& out) {
    const SpanReads reads = span_reads(sp.slots, u);
    shade_pixels<Float>(sp.x, sp.y, sp.count, sp.front_facing, u, reads, out, [&](int i, int n) { return span_inputs<Float>(sp, reads, i, n); });
}

}  // namespace

// One pixel's inputs, as the lanes interpolate them, for the paths that shade one fragment at
// a time (--threads 0, --break-pixel, alpha MASK's test, the blended surfaces).
TESSERA_SCALAR_ONLY(GBufferFragmentIn<float> gbuffer_inputs(const GBufferRun& r, const GBufferUniforms& u) {
    GBufferFragmentIn<float> in = run_inputs<float>(r, span_reads(r.slots, u), 0, 1);
    in.front_facing = r.front_facing;
    return in;
})

template <class Float>
void gbuffer_interpolate(const GBufferRun& r, const GBufferUniforms& u, const GBufferSpanInputs& to) {
    constexpr int W = kWidth<Float>;
    const SpanReads reads = span_reads(r.slots, u);
    for (int i = 0; i < r.count; i += W) {
        const int n = r.count - i < W ? r.count - i : W;
        store_inputs(run_inputs<Float>(r, reads, i, n), r.slots, reads, to, r.x - to.x + i, n);
    }
}
TESSERA_SHADER_ENTRY(gbuffer_interpolate, const GBufferRun&, const GBufferUniforms&, const GBufferSpanInputs&)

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
[[gnu::flatten]] void shade_span_lanes(const GBufferSpan& s, const GBufferUniforms& u, const GBufferTargets& out) {
    if (u.textured()) shade_span<Float>(s, u, out);
    else shade_span<Float>(s, u.without_textures(), out);
}

template <class Float>
void gbuffer_run(const GBufferRun& r, const GBufferUniforms& u, const GBufferTargets& out) {
    if constexpr (kScalar<Float>) shade_run<Float>(r, u, out);
    else shade_run_lanes<Float>(r, u, out);
}
TESSERA_SHADER_ENTRY(gbuffer_run, const GBufferRun&, const GBufferUniforms&, const GBufferTargets&)

template <class Float>
void gbuffer_shade(const GBufferSpan& s, const GBufferUniforms& u, const GBufferTargets& out) {
    if constexpr (kScalar<Float>) shade_span<Float>(s, u, out);
    else shade_span_lanes<Float>(s, u, out);
}
TESSERA_SHADER_ENTRY(gbuffer_shade, const GBufferSpan&, const GBufferUniforms&, const GBufferTargets&)

}  // namespace tessera::shaders
