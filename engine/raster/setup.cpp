#include "raster/setup.hpp"

#include <cmath>

#include "raster/fixed_point.hpp"
#include "raster/setup_terms.hpp"

namespace tessera::raster {
namespace {

std::int64_t snap(double window) { return static_cast<std::int64_t>(std::nearbyint(window * static_cast<double>(kSubpixelScale))); }

}  // namespace

bool to_window(const glm::vec4& clip, const Viewport& vp, WindowVertex& out) {
    const double inv_w = 1.0 / static_cast<double>(clip.w);
    const double nx = clip.x * inv_w, ny = clip.y * inv_w, nz = clip.z * inv_w;
    const double wx = (nx * 0.5 + 0.5) * vp.width, wy = (0.5 - ny * 0.5) * vp.height;  // window y points down
    // The clipper guarantees w > 0 and window coordinates inside the guard band, within
    // +-2^15 pixels (fixed_point.hpp); this keeps a caller that skipped it from converting
    // NaN or a value past the 16.8 format's range to an integer (undefined behaviour).
    if (!(std::fabs(wx) < kMaxWindowCoordinate) || !(std::fabs(wy) < kMaxWindowCoordinate) || !std::isfinite(nz)) return false;
    out.x = static_cast<std::int32_t>(snap(wx));
    out.y = static_cast<std::int32_t>(snap(wy));
    out.z = static_cast<float>(vp.reversed_depth ? nz : nz * 0.5 + 0.5);
    out.inv_w = static_cast<float>(inv_w);
    return true;
}

SetupResult setup_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, const Viewport& vp,
                           CullMode cull, FrontFace front, SetupTriangle& t, int order[3]) {
    WindowVertex w[3];
    if (!to_window(a, vp, w[0]) || !to_window(b, vp, w[1]) || !to_window(c, vp, w[2])) return SetupResult::ZeroArea;
    return setup_triangle(w[0], w[1], w[2], vp, cull, front, t, order);
}

SetupResult setup_triangle(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c, const Viewport& vp,
                           CullMode cull, FrontFace front, SetupTriangle& t, int order[3]) {
    // One triangle: setup_terms.hpp's arithmetic on std::int64_t, calling lab 6's rules
    // (coverage_rules.cpp), so the rules a student writes are the ones every frame rasterizes with.
    const SetupTerms<std::int64_t> s = set_up_terms<std::int64_t>({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, vp, cull, front);
    const auto result = static_cast<SetupResult>(s.result);
    if (result == SetupResult::Ok) write_set_up(s, a, b, c, t, order);
    return result;
}

}  // namespace tessera::raster
