#pragma once
// From view space to the pixel grid, for shaders that read the depth buffer at points they
// choose (SSAO's samples, the ray march's steps): the projection and the window transform
// folded into three rows, and a coordinate turned into a pixel that is always in the image.
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "shaders_cpp/lib/vec.hpp"

namespace tessera::shaders {
inline namespace TESSERA_ISA_NAMESPACE {

// The projection followed by the window transform (NDC [-1, 1] to pixels, y down), as three
// rows that give homogeneous pixel coordinates (x w, y w, w) of a view-space point. Both parts
// are linear, so a shader can transform a point and a few directions once and reach every
// sample as their weighted sum (docs/pipeline.md, "SSAO: what the fast path changed").
struct WindowRows {
    glm::vec4 x, y, w;
    template <class Float>
    vec3<Float> point(const vec3<Float>& p) const {  // (c0 x + c1 y) + (c2 z + c3), as glm sums
        const auto row = [&](const glm::vec4& r) { return (r.x * p.x + r.y * p.y) + (r.z * p.z + r.w); };
        return {row(x), row(y), row(w)};
    }
    template <class Float>
    vec3<Float> direction(const vec3<Float>& d) const {  // the linear part only
        const auto row = [&](const glm::vec4& r) { return (r.x * d.x + r.y * d.y) + r.z * d.z; };
        return {row(x), row(y), row(w)};
    }
};

inline WindowRows window_rows(const glm::mat4& projection, int width, int height) {
    const auto row = [&](int r) { return glm::vec4(projection[0][r], projection[1][r], projection[2][r], projection[3][r]); };
    // pixel x = (ndc_x + 1) W / 2 = (clip x + clip w) (W / 2) / clip w; pixel y = (clip w - clip y) (H / 2) / clip w.
    return {(row(0) + row(3)) * (0.5f * static_cast<float>(width)), (row(3) - row(1)) * (0.5f * static_cast<float>(height)), row(3)};
}

// A sample's pixel coordinate: floor(clamp(v, 0, last)), and 0 for NaN (always a pixel of the
// image, so the depth read is valid even for a sample that will not count).
template <class Float>
IntOf<Float> pixel_of(Float v, float last) {
    return simd::to_int(min(select(v > 0.0f, v, Float{} + 0.0f), Float{} + last));
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::shaders
