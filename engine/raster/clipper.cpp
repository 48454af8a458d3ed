#include "raster/clipper.hpp"

#include <array>
#include <cmath>

#include <glm/vec4.hpp>
#include <glm/ext/vector_double4.hpp>

namespace tessera::raster {
namespace {

// Plane i as a signed distance d(v) = dot(plane, v); inside when d >= 0.
constexpr int kPlaneCount = kClipPlaneCount;
// The near plane implies w >= znear > 0 for every real point, but the degenerate clip-space
// point (0, 0, 0, 0) — a vertex at the eye — lies on it; this plane removes it, so no vertex
// reaches the divide with w = 0 (found by the fuzzer: NaN window coordinates).
constexpr double kMinW = 1e-30;

// Evaluated in double, so that classification and intersection agree, and clipping
// vertices 10^6 viewports away still places the new vertex to a fraction of a pixel.
double distance(int plane, const glm::vec4& f, const ClipPlanes& p) {
    const glm::dvec4 v(f);
    const double gx = p.guard_x, gy = p.guard_y;
    switch (plane) {
        case 0: return v.w - kMinW;
        case 1: return p.reversed_depth ? v.w - v.z : v.z + v.w;  // near
        case 2: return p.reversed_depth ? v.z : v.w - v.z;        // far
        case 3: return gx * v.w - v.x;                            // guard band right
        case 4: return gx * v.w + v.x;                            // guard band left
        case 5: return gy * v.w - v.y;                            // guard band top
        default: return gy * v.w + v.y;                           // guard band bottom
    }
}

// The view frustum's x/y sides, only for trivial rejection.
float frustum_side(int side, const glm::vec4& v) {
    switch (side) {
        case 0: return v.w - v.x;
        case 1: return v.w + v.x;
        case 2: return v.w - v.y;
        default: return v.w + v.y;
    }
}

}  // namespace

Outcode outcode(const glm::vec4& v, const ClipPlanes& planes) {
    Outcode code = 0;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w)) code |= kNonFiniteBit;
    // !(d >= 0) also counts NaN as outside.
    for (int i = 0; i < kPlaneCount; ++i)
        if (!(distance(i, v, planes) >= 0.0)) code |= static_cast<Outcode>(1u << i);
    for (int s = 0; s < 4; ++s)
        if (frustum_side(s, v) < 0.0f) code |= static_cast<Outcode>(1u << (kClipPlaneCount + s));
    return code;
}

void clip_polygon(ClipScratch& s, int count, const ClipPlanes& planes) {
    const auto n = static_cast<std::size_t>(count);
    for (int plane = 0; plane < kPlaneCount && s.in.size() >= 3; ++plane) {
        s.out.clear();
        bool any_out = false;
        for (const auto& v : s.in) any_out = any_out || !(distance(plane, v.clip, planes) >= 0.0);
        if (!any_out) continue;
        for (std::size_t i = 0; i < s.in.size(); ++i) {
            const ClipPolygonVertex& cur = s.in[i];
            const ClipPolygonVertex& nxt = s.in[(i + 1) % s.in.size()];
            const bool cin = distance(plane, cur.clip, planes) >= 0.0, nin = distance(plane, nxt.clip, planes) >= 0.0;
            if (cin) s.out.push_back(cur);
            if (cin != nin) {
                // Interpolate from the inside vertex, so the same edge gives the same point
                // in both triangles that share it (no cracks along clipped shared edges).
                const bool from_cur = cin;
                const ClipPolygonVertex& a = from_cur ? cur : nxt;
                const ClipPolygonVertex& b = from_cur ? nxt : cur;
                const double da = distance(plane, a.clip, planes), db = distance(plane, b.clip, planes);
                const double t = da / (da - db);
                ClipPolygonVertex v;
                v.clip = glm::vec4(glm::dvec4(a.clip) + t * (glm::dvec4(b.clip) - glm::dvec4(a.clip)));
                v.varyings = s.varyings.size();
                s.varyings.resize(s.varyings.size() + n);
                for (std::size_t k = 0; k < n; ++k) {
                    const float va = s.varyings[a.varyings + k], vb = s.varyings[b.varyings + k];
                    s.varyings[v.varyings + k] = static_cast<float>(va + t * (static_cast<double>(vb) - va));
                }
                s.out.push_back(v);
            }
        }
        std::swap(s.in, s.out);
    }
}

}  // namespace tessera::raster
