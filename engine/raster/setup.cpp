#include "raster/setup.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/coverage_rules.hpp"
#include "raster/fixed_point.hpp"

namespace tessera::raster {
namespace {

std::int64_t snap(double window) { return static_cast<std::int64_t>(std::nearbyint(window * static_cast<double>(kSubpixelScale))); }

// Smallest pixel index whose centre (256 p + 128) is >= v, and largest whose centre is <= v.
std::int64_t first_pixel(std::int64_t v) {
    const std::int64_t t = v - kHalfPixel;
    return t >= 0 ? (t + kSubpixelScale - 1) / kSubpixelScale : -((-t) / kSubpixelScale);
}
std::int64_t last_pixel(std::int64_t v) {
    const std::int64_t t = v - kHalfPixel;
    return t >= 0 ? t / kSubpixelScale : -((-t + kSubpixelScale - 1) / kSubpixelScale);
}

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
    // The coverage rules are lab 6's file (coverage_rules.cpp), called once per triangle and
    // edge here, so the rules a student writes are the ones every frame rasterizes with.
    std::int64_t area = edge_function({a.x, a.y}, {b.x, b.y}, {c.x, c.y});
    // Cull only on an exactly zero fixed-point area: a triangle smaller than a pixel can still
    // cover a pixel centre, and dropping it would open holes in finely tessellated meshes.
    if (area == 0) return SetupResult::ZeroArea;
    // With y pointing down, counter-clockwise in NDC has a negative area here.
    const bool front_facing = front == FrontFace::CounterClockwise ? area < 0 : area > 0;
    if (cull == CullMode::Back && !front_facing) return SetupResult::BackFacing;
    // The pixels whose centres the bounds hold, clipped to the viewport (the same in either order).
    const std::int64_t min_x = first_pixel(std::min({a.x, b.x, c.x})), max_x = last_pixel(std::max({a.x, b.x, c.x}));
    const std::int64_t min_y = first_pixel(std::min({a.y, b.y, c.y})), max_y = last_pixel(std::max({a.y, b.y, c.y}));
    const std::int64_t x0 = std::max<std::int64_t>(min_x, 0), x1 = std::min<std::int64_t>(max_x, vp.width - 1);
    const std::int64_t y0 = std::max<std::int64_t>(min_y, 0), y1 = std::min<std::int64_t>(max_y, vp.height - 1);
    if (x0 > x1 || y0 > y1) return SetupResult::OutsideViewport;
    // One winding for every set-up triangle, area > 0: a negative one swaps corners 1 and 2.
    const bool swap = area < 0;
    const WindowVertex* v[3] = {&a, swap ? &c : &b, swap ? &b : &c};
    order[0] = 0, order[1] = swap ? 2 : 1, order[2] = swap ? 1 : 2;
    t.area = swap ? -area : area;
    for (int i = 0; i < 3; ++i) {
        t.x[i] = v[i]->x;
        t.y[i] = v[i]->y;
        t.z[i] = v[i]->z;
        t.inv_w[i] = v[i]->inv_w;
    }
    // The fill rule (D3D11 3.4.2.1) for this winding: samples exactly on an edge that is not
    // top or left are outside, which the tile loop applies as a bias of -1 on that edge. Edge
    // i runs from corner i + 1 to corner i + 2 (written out: GCC kept the loop, with its
    // (i + 1) % 3 by multiplications).
    const Fixed2 p[3] = {{v[0]->x, v[0]->y}, {v[1]->x, v[1]->y}, {v[2]->x, v[2]->y}};
    t.bias[0] = is_top_left(p[1], p[2]) ? 0 : -1;
    t.bias[1] = is_top_left(p[2], p[0]) ? 0 : -1;
    t.bias[2] = is_top_left(p[0], p[1]) ? 0 : -1;
    t.front_facing = front_facing;
    // (Inside a viewport of at most kMaxViewport = 2^14 pixels a side: 16 bits hold them.)
    t.min_x = static_cast<std::int16_t>(x0), t.max_x = static_cast<std::int16_t>(x1);
    t.min_y = static_cast<std::int16_t>(y0), t.max_y = static_cast<std::int16_t>(y1);
    return SetupResult::Ok;
}

}  // namespace tessera::raster
