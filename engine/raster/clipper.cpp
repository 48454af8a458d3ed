#include "raster/clipper.hpp"

#include <array>

namespace tessera::raster {
namespace {

// Plane i as a signed distance d(v) = dot(plane, v); inside when d >= 0.
constexpr int kPlaneCount = 6;

float distance(int plane, const glm::vec4& v, const ClipPlanes& p) {
    switch (plane) {
        case 0: return v.z + v.w;               // near: z >= -w (w > 0 after this plane)
        case 1: return v.w - v.z;               // far: z <= w
        case 2: return p.guard_x * v.w - v.x;   // guard band right
        case 3: return p.guard_x * v.w + v.x;   // guard band left
        case 4: return p.guard_y * v.w - v.y;   // guard band top
        default: return p.guard_y * v.w + v.y;  // guard band bottom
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

ClipResult classify(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, const ClipPlanes& planes) {
    bool cut = false;
    for (int i = 0; i < kPlaneCount; ++i) {
        const float da = distance(i, a, planes), db = distance(i, b, planes), dc = distance(i, c, planes);
        // !(d >= 0) also catches NaN, which the vertex stage has already rejected.
        const bool oa = !(da >= 0.0f), ob = !(db >= 0.0f), oc = !(dc >= 0.0f);
        if (oa && ob && oc) return ClipResult::Outside;
        cut = cut || oa || ob || oc;
    }
    for (int s = 0; s < 4; ++s)
        if (frustum_side(s, a) < 0.0f && frustum_side(s, b) < 0.0f && frustum_side(s, c) < 0.0f)
            return ClipResult::Outside;
    return cut ? ClipResult::Clipped : ClipResult::Inside;
}

void clip_polygon(ClipScratch& s, int count, const ClipPlanes& planes) {
    const auto n = static_cast<std::size_t>(count);
    for (int plane = 0; plane < kPlaneCount && s.in.size() >= 3; ++plane) {
        s.out.clear();
        bool any_out = false;
        for (const auto& v : s.in) any_out = any_out || !(distance(plane, v.clip, planes) >= 0.0f);
        if (!any_out) continue;
        for (std::size_t i = 0; i < s.in.size(); ++i) {
            const ClipPolygonVertex& cur = s.in[i];
            const ClipPolygonVertex& nxt = s.in[(i + 1) % s.in.size()];
            const float dc = distance(plane, cur.clip, planes), dn = distance(plane, nxt.clip, planes);
            const bool cin = dc >= 0.0f, nin = dn >= 0.0f;
            if (cin) s.out.push_back(cur);
            if (cin != nin) {
                // Interpolate from the inside vertex, so the same edge gives the same point
                // in both triangles that share it (no cracks along clipped shared edges).
                const bool from_cur = cin;
                const ClipPolygonVertex& a = from_cur ? cur : nxt;
                const ClipPolygonVertex& b = from_cur ? nxt : cur;
                const float da = from_cur ? dc : dn, db = from_cur ? dn : dc;
                const float t = da / (da - db);
                ClipPolygonVertex v;
                v.clip = a.clip + t * (b.clip - a.clip);
                v.varyings = s.varyings.size();
                s.varyings.resize(s.varyings.size() + n);
                for (std::size_t k = 0; k < n; ++k) {
                    const float va = s.varyings[a.varyings + k], vb = s.varyings[b.varyings + k];
                    s.varyings[v.varyings + k] = va + t * (vb - va);
                }
                s.out.push_back(v);
            }
        }
        std::swap(s.in, s.out);
    }
}

}  // namespace tessera::raster
