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

namespace tessera::shaders {
namespace {

// Given: a unit vector perpendicular to unit n (Duff et al. 2017, JCGT 6(1)), for when the
// noise vector is parallel to the normal and Gram-Schmidt has nothing left.
template <class Float>
vec3<Float> any_perpendicular(const vec3<Float>& n) {
    const Float sign = simd::sign_of(n.z);
    const Float a = -1.0f / (sign + n.z);
    const Float b = n.x * n.y * a;
    return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

}  // namespace

template <class Float>
mat3<Float> ssao_tbn(const vec3<Float>& normal, const vec3<Float>& noise) {
    // TODO 1: the tangent, by Gram-Schmidt (lecture: "TBN from the noise vector and the
    // normal"): the unit vector in the plane of `noise` and `normal` that is perpendicular to
    // `normal`. Where that vector is too short to normalise reliably (noise (nearly) parallel
    // to the normal, or zero), use any_perpendicular(normal), so the basis is never NaN.
    // TODO 2: the bitangent completes a right-handed basis. Return the columns
    // (tangent, bitangent, normal).
    (void)noise, (void)any_perpendicular<Float>;
    return mat3<Float>(vec3<Float>(glm::vec3(1, 0, 0)), vec3<Float>(glm::vec3(0, 1, 0)), normal);
}

TESSERA_SCALAR_ONLY(template mat3<float> ssao_tbn<float>(const vec3<float>&, const vec3<float>&);)

namespace {

// Given: a sample's pixel coordinate, floor(clamp(v, 0, last)), and 0 for NaN.
template <class Float>
IntOf<Float> pixel_of(Float v, float last) {
    return simd::to_int(min(select(v > 0.0f, v, Float{} + 0.0f), Float{} + last));
}

}  // namespace

template <class Float>
Float ssao_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace) {
    using vec3 = shaders::vec3<Float>;
    const vec4<Float> frag = texel(in.position, inv);
    const MaskOf<Float> covered = frag.w != 0.0f;  // background: nothing to occlude
    const vec3 frag_pos = frag.xyz() * (1.0f - u.center_offset);
    const vec3 normal = texel(in.normal, inv);
    // Given: this pixel's noise vector, from the 4x4 texture tiled over the screen.
    const IntOf<Float> noise_index = (inv.cell_y() & 3) * kNoiseSize + (inv.cell_x() & 3);
    const float* noise = &u.noise->front().x;
    const vec3 random_vec{simd::gather<Float>(noise, noise_index * 3), simd::gather<Float>(noise + 1, noise_index * 3),
                          simd::gather<Float>(noise + 2, noise_index * 3)};
    const mat3<Float> tbn = ssao_tbn(normal, random_vec);
    // TODO 3: for every kernel sample k in *u.kernel (README, steps 2-5):
    //   - place it in view space: in the hemisphere around frag_pos that the TBN orients
    //     along the normal, scaled by u.radius;
    //   - find the pixel it projects to with u.projection (transform_point gives clip space).
    //     Samples behind the camera, or whose projection is not finite, do not count. Tessera's
    //     images have row 0 at the top (NDC y = +1); pixel_of() clamps into the image;
    //   - read the depth buffer there (texel_at<Float>(in.view_depth, x, y): view-space z,
    //     -infinity for background) and decide whether the surface seen there occludes the
    //     sample, allowing u.bias;
    //   - weight an occluder by the range check, so that surfaces much farther than u.radius
    //     from frag_pos do not darken it (the lecture's smoothstep; smoothstep01 is given).
    // TODO 4: return the ambient accessibility: 1 unoccluded, 0 fully occluded; 1 on background.
    (void)tbn, (void)frag_pos, (void)trace, (void)pixel_of<Float>, (void)covered;
    return Float{} + 1.0f;
}
TESSERA_SCALAR_ONLY(template float ssao_fragment<float>(const Invocation<float>&, const SsaoInputs&, const SsaoUniforms&, SsaoTrace*);)

}  // namespace tessera::shaders

// Given: how the engine runs your shader.
#include "shaders_cpp/ssao_entry.inl"
