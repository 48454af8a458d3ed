#pragma once
// Stage 1, the geometry pass: a vertex shader that takes a mesh vertex to clip space and to
// view space, and a fragment shader that writes the G-buffer (view-space position and
// normal, albedo, emission, baked AO, metallic and roughness). View space is glTF's: right-handed, the camera looks down -Z.
#include <cstddef>
#include <type_traits>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/image.hpp"
#include "scene/scene.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

struct GBufferUniforms {
    glm::mat4 model_view{1.0f};
    glm::mat3 normal_matrix{1.0f};  // inverse transpose of model_view's upper 3x3
    glm::mat4 projection{1.0f};
    glm::vec4 base_color{1.0f};
    TextureBinding base_color_texture;  // none: untextured
    glm::vec3 emissive{0.0f};
    TextureBinding emissive_texture;
    TextureBinding occlusion_texture;  // baked AO, its red channel (glTF 3.9.4)
    float occlusion_strength = 1.0f;
    float metallic = 0.0f, roughness = 1.0f;
    TextureBinding metallic_roughness_texture;  // B: metallic, G: roughness (glTF 3.9.2)
    TextureBinding normal_texture;  // tangent space (glTF 3.9.3); bound only where the mesh has tangents
    float normal_scale = 1.0f;
    // -1 where model_view mirrors (a negative determinant): the bitangent, w cross(N, T),
    // turns with it, since a cross product of mirrored vectors is the mirrored one negated.
    float handedness = 1.0f;
    bool double_sided = false;
    // glTF 3.9.4, alpha mode MASK: the fragment exists only where its alpha >= alpha_cutoff.
    bool alpha_mask = false;
    float alpha_cutoff = 0.5f;

    // Whether the draw reads any texture: only then are its UVs' derivatives computed.
    bool textured() const { return base_color_texture || emissive_texture || occlusion_texture || metallic_roughness_texture || normal_texture; }
    // These uniforms with every binding textured() reads empty: where textured() is false, the
    // same values, but seen as empty by the compiler (the G-buffer's lane instantiation for
    // untextured draws, gbuffer_entry.inl).
    GBufferUniforms without_textures() const {
        GBufferUniforms u = *this;
        u.base_color_texture = u.emissive_texture = u.occlusion_texture = u.metallic_roughness_texture = u.normal_texture = {};
        return u;
    }
};

struct GBufferVertexInput {
    glm::vec3 position;  // object space
    glm::vec3 normal;
    glm::vec2 uv{0.0f};  // (0, 0) when the mesh has no TEXCOORD_0
    glm::vec4 color0{1.0f};  // COLOR_0, white when the mesh has none
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // TANGENT (w: the bitangent's sign), where a normal map needs it
};

// What the rasterizer interpolates (perspective-correct) between the vertices.
struct GBufferVaryings {
    glm::vec3 view_position;
    glm::vec3 view_normal;
    glm::vec2 uv;
    glm::vec4 color0{1.0f};
    glm::vec4 view_tangent{1.0f, 0.0f, 0.0f, 1.0f};
};

struct GBufferVertexOutput {
    glm::vec4 clip_position;
    GBufferVaryings varyings;
};

GBufferVertexOutput gbuffer_vertex(const GBufferVertexInput& in, const GBufferUniforms& u);

// The fragment shader's input, for one pixel (Float = float) or W adjacent pixels of a row
// (their triangles face the same way, so front_facing is the same for every lane). uv_dx and uv_dy are
// the UV's change one pixel right and one row down (GLSL's dFdx(uv), dFdy(uv)), which the
// texture unit turns into a mip level.
template <class Float>
struct GBufferFragmentIn {
    vec3<Float> view_position;
    vec3<Float> view_normal;
    vec2<Float> uv;
    bool front_facing = true;
    vec2<Float> uv_dx{Float{} + 0.0f, Float{} + 0.0f}, uv_dy{Float{} + 0.0f, Float{} + 0.0f};
    vec4<Float> color0{Float{} + 1.0f, Float{} + 1.0f, Float{} + 1.0f, Float{} + 1.0f};
    vec4<Float> view_tangent{Float{} + 1.0f, Float{} + 0.0f, Float{} + 0.0f, Float{} + 1.0f};
};

template <class Float>
struct GBufferFragmentOut {
    vec3<Float> view_position;
    vec3<Float> view_normal;  // unit length
    vec4<Float> albedo;       // linear
    vec3<Float> emissive;
    Float occlusion = Float{} + 1.0f;  // baked AO, 1 = unoccluded
    vec2<Float> material{Float{} + 0.0f, Float{} + 1.0f};  // metallic, roughness
};

template <class Float>
GBufferFragmentOut<Float> gbuffer_fragment(const GBufferFragmentIn<Float>& in, const GBufferUniforms& u);

// The G-buffer's targets (null where the frame does not write one) and how a fragment is
// stored in them: position with w = 1, albedo as 8-bit sRGB (GL_SRGB8_ALPHA8).
struct GBufferTargets {
    ImageRGBA32F* position = nullptr;
    ImageRGB32F* normal = nullptr;
    ImageRGBA8* albedo = nullptr;
    ImageRGB32F* emissive = nullptr;
    ImageR32F* occlusion = nullptr;
    ImageRG32F* material = nullptr;
};

// Where each varying is in a triangle's corners (the pass's layout; -1 = not interpolated).
struct GBufferSlots {
    int position = -1, normal = -1, uv = -1, color0 = -1, tangent = -1;
};

// The varyings the frame interpolates, at their slots of a vertex's `out` (the others are not
// written).
inline void pack_varyings(const GBufferVaryings& v, const GBufferSlots& s, float* out) {
    if (s.position >= 0) for (int i = 0; i < 3; ++i) out[s.position + i] = v.view_position[i];
    if (s.normal >= 0) for (int i = 0; i < 3; ++i) out[s.normal + i] = v.view_normal[i];
    if (s.uv >= 0) for (int i = 0; i < 2; ++i) out[s.uv + i] = v.uv[i];
    if (s.color0 >= 0) for (int i = 0; i < 4; ++i) out[s.color0 + i] = v.color0[i];
    if (s.tangent >= 0) for (int i = 0; i < 4; ++i) out[s.tangent + i] = v.view_tangent[i];
}

// The vertex stage over vertices first .. last - 1 of a mesh drawn with uniforms u: each
// vertex's attributes (glTF's defaults where the mesh has none) through gbuffer_vertex, its
// clip position into clip[i] and its varyings packed at varyings + i * stride. Compiled
// beside the vertex shader (gbuffer_entry.inl), which it inlines.
void gbuffer_vertices(const Mesh& mesh, std::size_t first, std::size_t last, const GBufferUniforms& u, const GBufferSlots& slots,
                      std::size_t stride, glm::vec4* clip, float* varyings);

// The fragment shader's inputs for a span of one row's pixels x .. x + n - 1, one array per
// component, pixel x + i at index i. Only the inputs the draw reads are written and read.
struct GBufferSpanInputs {
    int x = 0;
    float* view_position[3] = {};
    float* view_normal[3] = {};
    float* uv[2] = {};
    float* uv_dx[2] = {};
    float* uv_dy[2] = {};
    float* color0[4] = {};
    float* view_tangent[4] = {};

    // How many arrays that is, and the inputs whose arrays are kArrays consecutive stretches of
    // `stride` floats from `data`, in the order above, for the span from pixel x.
    static constexpr int kArrays = static_cast<int>(
        std::extent_v<decltype(view_position)> + std::extent_v<decltype(view_normal)> + std::extent_v<decltype(uv)> +
        std::extent_v<decltype(uv_dx)> + std::extent_v<decltype(uv_dy)> + std::extent_v<decltype(color0)> +
        std::extent_v<decltype(view_tangent)>);
    static GBufferSpanInputs over(float* data, std::ptrdiff_t stride, int x) {
        GBufferSpanInputs in;
        in.x = x;
        const auto bind = [&](auto& arrays) {
            for (float*& a : arrays) a = data, data += stride;
        };
        bind(in.view_position), bind(in.view_normal), bind(in.uv), bind(in.uv_dx), bind(in.uv_dy), bind(in.color0), bind(in.view_tangent);
        return in;
    }
};

// A run of pixels x .. x + count - 1 of row y that one triangle covers: its perspective-correct
// barycentric weights per pixel and the triangle's corner varyings (3 x stride floats).
struct GBufferRun {
    int x = 0, y = 0, count = 0;
    bool front_facing = true;
    const float* w[3] = {};           // `count` weights each
    const float* corners = nullptr;
    int stride = 0;
    GBufferSlots slots;
    TriangleGradients gradients;  // for the UV's derivatives, where the draw is textured
};

// Adjacent pixels of one row, owned by triangles of one draw that face the same way, shaded as
// one: a GPU packs the quads of several small triangles into one warp the same way.
struct GBufferSpan {
    int x = 0, y = 0, count = 0;
    bool front_facing = true;
    GBufferSlots slots;
    GBufferSpanInputs inputs;  // interpolated, each run at its place (gbuffer_interpolate)
};

// The fragment shader's input at the run's first pixel (one fragment at a time, scalar): the
// rasterizer's interpolation of the inputs the draw reads, as the lane paths make them.
GBufferFragmentIn<float> gbuffer_inputs(const GBufferRun& run, const GBufferUniforms& u);

// A run that is a span of its own: interpolated and shaded at once, W pixels (or one) at a
// time, and stored.
template <class Float>
void gbuffer_run(const GBufferRun& run, const GBufferUniforms& u, const GBufferTargets& out);

// The rasterizer's interpolation of a run's pixels into the inputs of the span it is part of,
// one pixel (Float = float) or W at a time.
template <class Float>
void gbuffer_interpolate(const GBufferRun& run, const GBufferUniforms& u, const GBufferSpanInputs& to);

// The fragment shader over a span whose inputs are interpolated, one pixel (Float = float) or
// W at a time, whichever triangle each pixel belongs to, and the stores.
template <class Float>
void gbuffer_shade(const GBufferSpan& span, const GBufferUniforms& u, const GBufferTargets& out);

// Alpha MASK's test (glTF 3.9.4): whether the fragment covers its pixel, its alpha (the
// fragment shader's albedo.a) at least the cutoff. The visibility phase asks it of each
// fragment of a masked draw that passes the depth test, before it writes depth.
bool gbuffer_covers(const GBufferFragmentIn<float>& in, const GBufferUniforms& u);

// Stores one pixel's fragment (the scalar instantiation's store, for the per-fragment path).
void gbuffer_store(const GBufferTargets& out, int x, int y, const GBufferFragmentOut<float>& o);

// One pixel through the scalar instantiation, with glm types (tests and graders).
struct GBufferFragmentInput {
    GBufferVaryings varyings;
    bool front_facing = true;
    glm::vec2 uv_dx{0.0f}, uv_dy{0.0f};  // dFdx(uv), dFdy(uv); zero: the texture's level 0
};

struct GBufferFragmentOutput {
    glm::vec3 view_position;
    glm::vec3 view_normal;  // unit length
    glm::vec4 albedo;       // linear
    glm::vec3 emissive;
    float occlusion;
    glm::vec2 material;  // metallic, roughness
};

inline GBufferFragmentOutput gbuffer_fragment(const GBufferFragmentInput& in, const GBufferUniforms& u) {
    const GBufferVaryings& v = in.varyings;
    const GBufferFragmentOut<float> o =
        gbuffer_fragment<float>({vec3<float>(v.view_position), vec3<float>(v.view_normal), {v.uv.x, v.uv.y}, in.front_facing,
                                 {in.uv_dx.x, in.uv_dx.y}, {in.uv_dy.x, in.uv_dy.y}, {v.color0.x, v.color0.y, v.color0.z, v.color0.w},
                                 {v.view_tangent.x, v.view_tangent.y, v.view_tangent.z, v.view_tangent.w}}, u);
    return {o.view_position, o.view_normal, {o.albedo.x, o.albedo.y, o.albedo.z, o.albedo.w}, o.emissive, o.occlusion,
            {o.material.x, o.material.y}};
}

}  // namespace tessera::shaders
