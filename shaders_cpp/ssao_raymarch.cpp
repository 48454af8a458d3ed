// Stage 2b, ray-marched AO: one source for one pixel (Float = float) and W pixels at a time.
// Each lane marches its own rays; a lane whose ray is blocked keeps stepping with the others
// (a mask), and the whole invocation stops a ray early only once every lane's is blocked.
#include "shaders_cpp/ssao_raymarch.hpp"

#include <algorithm>
#include <cmath>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "shaders_cpp/lib/window.hpp"

namespace tessera::shaders {

TESSERA_SCALAR_ONLY(void raymarch_budget(int samples, int& rays, int& steps) {
    steps = 1;
    while (4 * steps * steps <= samples) steps *= 2;
    rays = std::max(1, samples / steps);
})

TESSERA_SCALAR_ONLY(std::vector<glm::vec3> make_raymarch_directions(int rays) {
    // Vogel's spiral: equal-area rings (r^2 uniform) turned by the golden angle, so any subset
    // of consecutive directions covers the disc evenly; lifted by Malley's method, equal areas
    // on the disc become equal cosine-weighted solid angles on the hemisphere.
    constexpr double kGoldenAngle = 2.39996322972865332;
    std::vector<glm::vec3> out;
    out.reserve(static_cast<std::size_t>(std::max(0, rays)));
    for (int i = 0; i < rays; ++i) {
        const double r2 = (i + 0.5) / rays, phi = kGoldenAngle * i, r = std::sqrt(r2);
        out.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                         static_cast<float>(std::sqrt(1.0 - r2)));
    }
    return out;
})

TESSERA_SCALAR_ONLY(RotationTexture make_raymarch_rotations(const NoiseTexture& noise) {
    RotationTexture out;
    for (std::size_t i = 0; i < noise.size(); ++i) {
        const float x = noise[i].x, y = noise[i].y, len = std::sqrt(x * x + y * y);
        out[i] = len > 0.0f ? glm::vec2(x / len, y / len) : glm::vec2(1.0f, 0.0f);
    }
    return out;
})

namespace {

// A 4x4 ordered-dither (Bayer) matrix: where along its steps each pixel of a 4x4 block starts
// its march. Every block tries all 16 offsets, which the 4x4 blur then averages, as the noise
// texture's 16 rotations are.
constexpr float kBayer4[16] = {0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};

}  // namespace

template <class Float>
Float raymarch_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const RayMarchUniforms& u) {
    using vec3 = shaders::vec3<Float>;
    const vec4<Float> frag = texel(in.position, inv);
    const MaskOf<Float> covered = frag.w != 0.0f;  // background: nothing to occlude
    if (!any(covered)) return Float{} + 1.0f;      // no lane has a surface: no ray is marched
    const vec3 normal = texel(in.normal, inv);
    // The rays start off the surface, as the ray-traced truth's do, so that the surface's own
    // pixels in the depth buffer do not block them. The depth buffer holds the surface at pixel
    // centres only: half a pixel from one, a plane seen at angle a from its normal has moved by
    // up to half a pixel's footprint times tan(a) along the view ray. The lift covers that, so
    // no ray is blocked by its own plane (up to a tenth of the radius, at grazing angles).
    const bool ortho = u.projection[2][3] == 0.0f;
    const vec3 p = frag.xyz();
    const vec3 view = ortho ? vec3(glm::vec3(0.0f, 0.0f, 1.0f)) : normalize(-p);
    const Float cos_a = max(abs(dot(normal, view)), Float{} + 1e-3f);
    const Float tan_a = sqrt(max(1.0f - cos_a * cos_a, Float{} + 0.0f)) / cos_a;
    const float footprint_per_depth = 2.0f / (u.projection[1][1] * static_cast<float>(in.view_depth.height()));
    const Float footprint = ortho ? Float{} + footprint_per_depth : abs(p.z) * footprint_per_depth;
    const Float lift = u.bias + min(0.5f * footprint * tan_a, Float{} + 0.1f * u.radius);
    const vec3 origin = p + normal * lift;

    // The pixel's frame: any tangent, turned about the normal by the noise texture's rotation,
    // so each pixel of a 4x4 block gets the directions at a different angle.
    const IntOf<Float> cell = (inv.cell_y() & 3) * kNoiseSize + (inv.cell_x() & 3);
    const float* rotation = &u.rotations->front().x;
    constexpr int kRotationFloats = 2 * kNoiseSize * kNoiseSize;
    const Float c = simd::gather_table<kRotationFloats, Float>(rotation, cell * 2),
                s = simd::gather_table<kRotationFloats, Float>(rotation, cell * 2 + 1);
    const vec3 t0 = any_perpendicular(normal), b0 = cross(normal, t0);
    const vec3 tangent = t0 * c + b0 * s, bitangent = b0 * c - t0 * s;
    const Float start = simd::gather_table<16, Float>(kBayer4, cell);

    // A point along a ray, o + d t, is c + a t in homogeneous pixel coordinates (the projection
    // is linear): one point and one direction per ray, one reciprocal of w per step.
    const int width = in.view_depth.width(), height = in.view_depth.height();
    const WindowRows window = window_rows(u.projection, width, height);
    const vec3 centre = window.point(origin);
    const IntOf<Float> own_x = inv.pixel_x(), own_y = inv.pixel_y();
    Float open = Float{} + 0.0f;
    for (const glm::vec3& k : *u.directions) {
        const vec3 dir = tangent * k.x + bitangent * k.y + normal * k.z;
        const vec3 along = window.direction(dir * u.radius);
        const Float along_z = dir.z * u.radius;
        MaskOf<Float> blocked = frag.w == 0.0f;
        for (int step = 0; step < u.steps; ++step) {
            // The step's point, at a fraction of the radius: one stratum per step, jittered
            // within it by the pixel's place in the dither matrix, and the last step at the
            // radius itself. A ray that enters a solid occluder stays inside it, so the last
            // step alone finds every occluder the ray enters within the radius, the truth's
            // event; the earlier steps find the thin ones it leaves again.
            const bool last = step == u.steps - 1;
            const Float f = last ? Float{} + 1.0f
                                 : ((16.0f * static_cast<float>(step + 1) - 0.5f) - start) / (16.0f * static_cast<float>(u.steps));
            // Where the step's point lands: its homogeneous pixel coordinates h, then h / w. A
            // point behind the eye (w <= 0) or outside the image meets nothing there.
            const vec3 h = centre + along * f;
            const Float point_z = origin.z + along_z * f;
            const Float rcp = 1.0f / h.z;
            const Float x = h.x * rcp, y = h.y * rcp;
            const MaskOf<Float> seen = (h.z > 0.0f) & (x >= 0.0f) & (y >= 0.0f) & (x < static_cast<float>(width)) &
                                       (y < static_cast<float>(height));
            const IntOf<Float> column = pixel_of(x, width - 1.0f), row = pixel_of(y, height - 1.0f);
            // The surface's own pixel says only where the ray started.
            const MaskOf<Float> elsewhere = (column != own_x) | (row != own_y);
            const Float surface_z = texel_at<Float>(in.view_depth, column, row);
            // Behind the surface seen there (view z grows toward the camera), but by less than
            // the thickness that surface is taken to have: inside it. Background (-infinity)
            // is in front of nothing.
            const Float behind = surface_z - point_z;
            blocked = blocked | (seen & elsewhere & (behind > u.bias) & (behind < u.thickness));
            if (all(blocked)) break;
        }
        open += select(blocked, Float{} + 0.0f, Float{} + 1.0f);
    }
    return select(covered, open / static_cast<float>(u.directions->size()), Float{} + 1.0f);
}
TESSERA_SCALAR_ONLY(template float raymarch_fragment<float>(const Invocation<float>&, const SsaoInputs&, const RayMarchUniforms&);)

template <class Float>
void raymarch_block(const Block& block, const SsaoInputs& in, const RayMarchUniforms& u, ImageR32F& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, raymarch_fragment(inv, in, u)); });
}
TESSERA_SHADER_ENTRY(raymarch_block, const Block&, const SsaoInputs&, const RayMarchUniforms&, ImageR32F&)

}  // namespace tessera::shaders
