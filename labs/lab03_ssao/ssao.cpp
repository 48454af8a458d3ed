// Lab 3: the SSAO shader. Edit this file only; see README.md in this folder.
//
// `Float` is float when one pixel is shaded (what you step through in the debugger) and a
// vector of 4, 8 or 16 pixels' values when tessera render runs fast: the same code for both,
// as a GPU runs one shader invocation per SIMD lane. So write it as a GPU shader: where one
// pixel would take a branch, compute both sides and pick per lane with select(mask, a, b);
// any(mask) asks whether some lane needs a costly step at all.
#include "shaders_cpp/ssao.hpp"

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "shaders_cpp/lib/window.hpp"

namespace tessera::shaders {

template <class Float>
mat3<Float> ssao_tbn(const vec3<Float>& normal, const vec3<Float>& noise) {
    // TODO 1: an orthonormal, right-handed basis whose third axis is `normal` and whose first
    // is `noise` made perpendicular to it (the lecture's Gram-Schmidt; README, step 1), as the
    // columns (tangent, bitangent, normal). Invariant: never NaN. Where `noise` has (almost)
    // nothing left once made perpendicular, the tangent is any_perpendicular(normal)
    // (given, in shaders_cpp/lib/vec.hpp).
    (void)noise, (void)any_perpendicular<Float>;
    return mat3<Float>(vec3<Float>(glm::vec3(1, 0, 0)), vec3<Float>(glm::vec3(0, 1, 0)), normal);
}

TESSERA_SCALAR_ONLY(template mat3<float> ssao_tbn<float>(const vec3<float>&, const vec3<float>&);)

template <class Float>
Float ssao_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace) {
    using vec3 = shaders::vec3<Float>;
    const vec4<Float> frag = texel(in.position, inv);
    const MaskOf<Float> covered = frag.w != 0.0f;  // background: nothing to occlude
    const vec3 frag_pos = frag.xyz() * (1.0f - u.center_offset);
    const vec3 normal = texel(in.normal, inv);
    // Given: this pixel's noise vector, from the 4x4 texture tiled over the screen.
    const IntOf<Float> noise_index = (inv.cell_y() & 3) * kNoiseSize + (inv.cell_x() & 3);
    const vec3 random_vec = texel_at<Float>(*u.noise, noise_index);
    const mat3<Float> tbn = ssao_tbn(normal, random_vec);
    // TODO 2: the lecture's SSAO estimate at frag_pos from the samples of *u.kernel, oriented
    // by the TBN and scaled by u.radius (README, steps 2-6). What the engine gives you:
    //   - u.projection takes view space to clip space (transform_point); Tessera's images have
    //     row 0 at the top, and pixel_of() (shaders_cpp/lib/window.hpp) turns a coordinate into a
    //     pixel inside the image;
    //   - texel_at<Float>(in.view_depth, x, y) is the view-space z seen at a pixel, -infinity
    //     where nothing was drawn; u.bias is the depth tolerance, smoothstep01 is given.
    // Invariants: a sample behind the camera, or whose projection is not finite, occludes
    // nothing; no surface farther than about u.radius from frag_pos darkens it (range check).
    // TODO 3: return the ambient accessibility: 1 unoccluded, 0 fully occluded, 1 on background.
    (void)tbn, (void)frag_pos, (void)trace, (void)pixel_of<Float>, (void)covered;
    return Float{} + 1.0f;
}
TESSERA_SCALAR_ONLY(template float ssao_fragment<float>(const Invocation<float>&, const SsaoInputs&, const SsaoUniforms&, SsaoTrace*);)

}  // namespace tessera::shaders

// Given: how the engine runs your shader.
#include "shaders_cpp/ssao_entry.inl"
