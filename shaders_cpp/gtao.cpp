// Stage 2b, the alternative: ground-truth ambient occlusion (Jimenez et al. 2016), one source
// for one pixel (Float = float) and W pixels at a time. Each lane walks its own slices; a lane
// whose walk leaves the screen stops there (a mask), as the one-pixel loop would `break`.
#include "shaders_cpp/gtao.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {
namespace {

template <class Float>
Float saturate(Float v) {
    return clamp(v, Float{} + 0.0f, Float{} + 1.0f);
}

// floor(v) as an int, for |v| < 2^31 (the caller keeps v on or near the screen); NaN gives 0.
template <class Float>
IntOf<Float> floor_int(Float v) {
    const Float safe = select(abs(v) < 1e9f, v, Float{} + 0.0f);
    const IntOf<Float> t = simd::to_int(safe);  // toward zero
    return select(simd::to_float<Float>(t) > safe, t - 1, t);
}

// The highest horizon seen walking from the pixel along `screen_dir` (pixels per unit of t):
// the largest cosine between the view vector and the direction to a depth-buffer point
// within the radius. Farther points fade toward the tangent-plane horizon `low_cos`, so
// occluders just outside the radius do not pop in (XeGTAO's distance falloff).
template <class Float>
Float horizon_cos(const Invocation<Float>& inv, const vec2<Float>& screen_dir, Float jitter, const GtaoInputs& in, const GtaoUniforms& u,
                  const vec3<Float>& p, const vec3<Float>& v, const vec3<Float>& axis, Float low_cos) {
    // Occluders fade out over the outer 10 % of the radius: enough to avoid popping, narrow
    // enough to keep to the hard radius the ray-traced reference uses (XeGTAO's default
    // fades over 61.5 %, which measured 0.064 vs 0.036 mean error on the corner test).
    const float falloff_range = 0.1f * u.radius;
    const int width = in.position.width(), height = in.position.height();
    const Float x = simd::to_float<Float>(inv.pixel_x()), y = simd::to_float<Float>(inv.pixel_y());
    Float best = low_cos;
    MaskOf<Float> walking = x == x;  // every lane, until its walk leaves the screen
    const Float dir_len = sqrt(screen_dir.x * screen_dir.x + screen_dir.y * screen_dir.y);
    for (int step = 0; step < u.steps; ++step) {
        // Quadratic spacing puts more taps close to the pixel, where occluders matter most.
        Float t = (jitter + static_cast<float>(step)) / static_cast<float>(u.steps);
        t = t * t;
        vec2<Float> offset{screen_dir.x * t, screen_dir.y * t};
        // At least the next pixel.
        const MaskOf<Float> short_step = sqrt(offset.x * offset.x + offset.y * offset.y) < 1.0f;
        offset = {select(short_step, screen_dir.x / dir_len, offset.x), select(short_step, screen_dir.y / dir_len, offset.y)};
        const IntOf<Float> sx = floor_int((x + 0.5f) + offset.x), sy = floor_int((y + 0.5f) + offset.y);
        walking = walking & (sx >= 0) & (sy >= 0) & (sx < width) & (sy < height);
        if (!any(walking)) break;
        const IntOf<Float> index = (select(walking, sy, IntOf<Float>{} + 0) * width + select(walking, sx, IntOf<Float>{} + 0)) * 4;
        const float* texels = &in.position.data()->x;
        const vec3<Float> s{simd::gather<Float>(texels, index), simd::gather<Float>(texels + 1, index), simd::gather<Float>(texels + 2, index)};
        const MaskOf<Float> drawn = simd::gather<Float>(texels + 3, index) != 0.0f;  // background occludes nothing
        // The tap lands on a pixel centre, a little off the slice plane: measure its angle in
        // the plane (drop its component along the slice axis), so a flat surface reads as
        // its own tangent and not as a hair of occlusion.
        vec3<Float> delta = s - p;
        const Float dist = length(delta);
        delta = delta - axis * dot(delta, axis);
        const Float in_plane = length(delta);
        const MaskOf<Float> counts = walking & drawn & (dist > 0.0f) & (in_plane > 0.0f);
        const Float weight = saturate((u.radius - dist) / falloff_range);  // 1 near, 0 at the radius
        const Float shc = dot(delta / in_plane, v);
        best = select(counts, max(best, low_cos + (shc - low_cos) * weight), best);
    }
    return best;
}

}  // namespace

TESSERA_SCALAR_ONLY(void gtao_budget(int samples, int& slices, int& steps) {
    slices = std::max(1, samples / 8);
    steps = std::max(1, samples / (2 * slices));
})

template <class Float>
Float gtao_fragment(const Invocation<Float>& inv, const GtaoInputs& in, const GtaoUniforms& u) {
    using vec3 = shaders::vec3<Float>;
    const vec4<Float> frag = texel(in.position, inv);
    const vec3 p = frag.xyz();
    const vec3 n = texel(in.normal, inv);
    const bool ortho = u.projection[2][3] == 0.0f;
    const vec3 v = ortho ? vec3(glm::vec3(0.0f, 0.0f, 1.0f)) : normalize(-p);  // toward the eye
    // The radius in pixels at this depth (the projection's y scale maps view units to NDC).
    const Float ndc_per_unit = u.projection[1][1] / (ortho ? Float{} + 1.0f : max(-p.z, Float{} + 1e-30f));
    const Float radius_px = u.radius * ndc_per_unit * 0.5f * static_cast<float>(in.position.height());
    // Background, or a radius of less than a pixel (nothing to find): unoccluded.
    const MaskOf<Float> shaded = (frag.w != 0.0f) & (radius_px >= 1.0f);
    if (!any(shaded)) return Float{} + 1.0f;  // no lane to shade: no slice is walked

    const IntOf<Float> noise_index = (inv.cell_y() & 3) * kNoiseSize + (inv.cell_x() & 3);
    const vec3 noise = texel_at<Float>(*u.noise, noise_index);
    const Float noise_x = noise.x, noise_y = noise.y;
    const Float slice_jitter = atan2(noise_y, noise_x) / (2.0f * kPi) + 0.5f;
    const Float step_jitter = abs(noise_x);
    Float visibility = Float{} + 0.0f;
    for (int slice = 0; slice < u.slices; ++slice) {
        const Float phi = (slice_jitter + static_cast<float>(slice)) * kPi / static_cast<float>(u.slices);
        // The slice plane holds the view vector and this direction (view space, z = 0).
        Float sin_phi, cos_phi;
        sincos(phi, sin_phi, cos_phi);
        const vec3 direction(cos_phi, sin_phi, Float{} + 0.0f);
        const vec3 ortho_direction = direction - v * dot(direction, v);
        const vec3 axis = normalize(cross(ortho_direction, v));
        // The normal projected into the slice plane, and its angle n from the view vector.
        const vec3 projected_normal = n - axis * dot(n, axis);
        const Float projected_len = length(projected_normal);
        const MaskOf<Float> has_arc = projected_len > 1e-6f;  // else the normal is the slice's axis: the arc is empty
        const Float sign_n = select(dot(ortho_direction, projected_normal) >= 0.0f, Float{} + 1.0f, Float{} - 1.0f);
        const Float cos_n = saturate(dot(projected_normal, v) / projected_len);
        const Float angle_n = sign_n * acos(cos_n);
        // Screen y points down, view y up.
        const vec2<Float> screen_dir{direction.x * radius_px, -direction.y * radius_px};
        const Float h1_cos = horizon_cos(inv, screen_dir, step_jitter, in, u, p, v, axis, cos(angle_n + kHalfPi));
        const Float h0_cos = horizon_cos(inv, vec2<Float>{-screen_dir.x, -screen_dir.y}, step_jitter, in, u, p, v, axis, cos(angle_n - kHalfPi));
        // Horizon angles, clamped to the hemisphere around the projected normal.
        const Float h0 = angle_n + max(-acos(h0_cos) - angle_n, Float{} - kHalfPi);
        const Float h1 = angle_n + min(acos(h1_cos) - angle_n, Float{} + kHalfPi);
        // The cosine-weighted visible arc between them, in closed form (the paper's eq. 10).
        const Float sin_n = sin(angle_n);
        const Float arc0 = (cos_n + 2.0f * h0 * sin_n - cos(2.0f * h0 - angle_n)) / 4.0f;
        const Float arc1 = (cos_n + 2.0f * h1 * sin_n - cos(2.0f * h1 - angle_n)) / 4.0f;
        visibility += select(has_arc, projected_len * (arc0 + arc1), Float{} + 0.0f);
    }
    return select(shaded, saturate(visibility / static_cast<float>(u.slices)), Float{} + 1.0f);
}
TESSERA_SCALAR_ONLY(template float gtao_fragment<float>(const Invocation<float>&, const GtaoInputs&, const GtaoUniforms&);)

template <class Float>
void gtao_block(const Block& block, const GtaoInputs& in, const GtaoUniforms& u, ImageR32F& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, gtao_fragment(inv, in, u)); });
}
TESSERA_SHADER_ENTRY(gtao_block, const Block&, const GtaoInputs&, const GtaoUniforms&, ImageR32F&)

}  // namespace tessera::shaders
