// Stage 2b: SSAO with a normal-oriented hemisphere kernel (Chapman 2013; LearnOpenGL ssao.fs).
// One source for every path: `Float` is float when one pixel is shaded (--threads 0, the
// debugger, the trace) and a vector of W pixels' values on the fast path, as a GPU runs one
// invocation per SIMD lane. Where GLSL would branch, a lane uses a mask (select).
#include "shaders_cpp/ssao.hpp"

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "shaders_cpp/lib/window.hpp"

namespace tessera::shaders {

// Gram-Schmidt. When the noise vector is (nearly) parallel to the normal, any vector
// perpendicular to the normal is used instead, so the basis is never NaN.
template <class Float>
mat3<Float> ssao_tbn(const vec3<Float>& normal, const vec3<Float>& noise) {
    // Gram-Schmidt: remove from the noise vector its component along the normal.
    const vec3<Float> t = noise - normal * dot(noise, normal);
    const Float len = length(t);
    // 1e-4 relative to |noise| keeps the tangent's direction accurate to ~1e-3 rad in float.
    const MaskOf<Float> usable = (len > 1e-4f * length(noise)) & (len > 0.0f);
    const vec3<Float> tangent = select(usable, t / len, any_perpendicular(normal));
    const vec3<Float> bitangent = cross(normal, tangent);
    return mat3<Float>(tangent, bitangent, normal);
}

TESSERA_SCALAR_ONLY(template mat3<float> ssao_tbn<float>(const vec3<float>&, const vec3<float>&);)

template <class Float>
Float ssao_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace) {
    using vec3 = shaders::vec3<Float>;
    const vec4<Float> frag = texel(in.position, inv);
    const MaskOf<Float> covered = frag.w != 0.0f;  // background: nothing to occlude
    // Optionally pulled toward the eye (at the view-space origin) by a fraction of its distance:
    // at grazing angles the depth buffer's own rounding then no longer occludes the surface
    // (XeGTAO, Intel 2021, "viewspaceZ * 0.99999").
    const vec3 frag_pos = frag.xyz() * (1.0f - u.center_offset);
    const vec3 normal = texel(in.normal, inv);
    // The 4x4 noise texture tiles the screen: each pixel of a 4x4 block rotates the kernel
    // differently, and the blur pass averages the 16 rotations away. (At half resolution it
    // tiles the grid of pixels AO is computed at.)
    const IntOf<Float> noise_index = (inv.cell_y() & 3) * kNoiseSize + (inv.cell_x() & 3);
    const vec3 random_vec = texel_at<Float>(*u.noise, noise_index);
    const mat3<Float> tbn = ssao_tbn(normal, random_vec);
    if constexpr (kScalar<Float>)
        if (trace) *trace = {random_vec, tbn[0], tbn[1], {}, 1.0f};

    // Each sample is P + TBN k radius, projected to the screen. Both steps are linear in k,
    // so the matrices are applied once per pixel, not once per sample: the pixel's position
    // and its radius-scaled basis vectors, taken by the projection and the window transform to
    // homogeneous pixel coordinates (x right, y down, w), and each sample's is then their
    // k-weighted sum (docs/pipeline.md, "SSAO: what the fast path changed").
    const int width = in.view_depth.width(), height = in.view_depth.height();
    const WindowRows window = window_rows(u.projection, width, height);
    const vec3 centre = window.point(frag_pos);
    const vec3 along_t = window.direction(tbn[0] * u.radius), along_b = window.direction(tbn[1] * u.radius),
               along_n = window.direction(tbn[2] * u.radius);
    Float occlusion = Float{} + 0.0f;
    for (const glm::vec3& k : *u.kernel) {
        // The sample in view space (its z is what the depth buffer is compared with)...
        const Float sample_z = frag_pos.z + (tbn[0].z * k.x + tbn[1].z * k.y + tbn[2].z * k.z) * u.radius;
        // ...and on the screen: homogeneous pixel coordinates, then one reciprocal of w.
        const vec3 screen = centre + along_t * k.x + along_b * k.y + along_n * k.z;
        const MaskOf<Float> in_front = screen.z > 0.0f;  // not behind the camera (radius > depth)
        const Float inv_w = 1.0f / screen.z;
        const Float px = screen.x * inv_w, py = screen.y * inv_w;
        const MaskOf<Float> on_screen = in_front & simd::is_finite(px) & simd::is_finite(py);
        const IntOf<Float> sx = pixel_of(px, width - 1.0f), sy = pixel_of(py, height - 1.0f);
        const Float sample_depth = texel_at<Float>(in.view_depth, sx, sy);
        // Occluded when the surface seen at that pixel is in front of the sample (view space
        // z grows toward the camera). Background (-infinity) is in front of nothing.
        const MaskOf<Float> occluded = on_screen & (sample_depth >= sample_z + u.bias);
        // The range check fades out occluders much farther away than the radius, which would
        // otherwise darken silhouettes (halos): smoothstep(0, 1, radius / |dz|), which is 1
        // wherever |dz| <= radius.
        // Most samples have no such occluder, so the fade is computed only where one does.
        const Float dz = abs(frag_pos.z - sample_depth);
        const MaskOf<Float> far = occluded & (dz > u.radius);
        Float range = Float{} + 1.0f;
        if (any(far)) range = select(far, smoothstep01(u.radius / dz), range);
        occlusion += select(occluded, range, Float{} + 0.0f);
        if constexpr (kScalar<Float>)
            if (trace) {
                const bool background = sample_depth == -__builtin_inff();
                const vec3 rotated = tbn * shaders::vec3<float>(k);
                trace->samples.push_back({k, rotated, frag_pos + rotated * u.radius, in_front ? sx : -1, in_front ? sy : -1,
                                          background ? 0.0f : sample_depth, background || !on_screen ? 0.0f : range, occluded,
                                          !in_front ? "behind the camera" : (!on_screen ? "off the screen" : (background ? "lands on background" : ""))});
            }
    }
    const Float ao = select(covered, 1.0f - occlusion / static_cast<float>(u.kernel->size()), Float{} + 1.0f);
    if constexpr (kScalar<Float>)
        if (trace) trace->ao = ao;
    return ao;
}
TESSERA_SCALAR_ONLY(template float ssao_fragment<float>(const Invocation<float>&, const SsaoInputs&, const SsaoUniforms&, SsaoTrace*);)

}  // namespace tessera::shaders

#include "shaders_cpp/ssao_entry.inl"
