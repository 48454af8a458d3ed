#include "raster/clipper.hpp"

#include <array>
#include <cmath>

#include <glm/vec4.hpp>
#include <glm/ext/vector_double4.hpp>

#include "raster/corner_terms.hpp"

namespace tessera::raster {
namespace {

constexpr int kPlaneCount = kClipPlaneCount;

// The distances (corner_terms.hpp) of a vertex's float coordinates.
double distance(int plane, const glm::vec4& v, const ClipPlanes& p) { return clip_distance(plane, widen(v), p); }

}  // namespace

Outcode outcode(const glm::vec4& v, const ClipPlanes& planes) { return static_cast<Outcode>(outcode_of(widen(v), planes)); }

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
