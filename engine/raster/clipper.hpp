#pragma once
// Homogeneous clipping (Sutherland-Hodgman against planes in clip space, before the divide:
// Blinn & Newell 1978). Only the near and far planes are always clipped; x and y are clipped
// to the guard band, and only when a vertex would leave it, so ordinary triangles that poke
// out of the viewport are left to the rasterizer's scissor.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace tessera::raster {

// A vertex in clip space with its varyings (a pointer into the caller's storage).
struct ClipPolygonVertex {
    glm::vec4 clip;
    std::size_t varyings;  // offset of this vertex's varyings in ClipScratch::varyings
};

struct ClipScratch {
    std::vector<ClipPolygonVertex> in, out;
    std::vector<float> varyings;
};

struct ClipPlanes {
    float guard_x = 1.0f;  // |x| <= guard_x * w keeps x inside the guard band
    float guard_y = 1.0f;
    // Standard depth: near z >= -w, far z <= w. Reversed: near z <= w, far z >= 0.
    bool reversed_depth = false;
};

// The most triangles one triangle's fan can have: each of the 7 planes (w > 0, near, far,
// the guard band's four sides) adds at most one corner to a convex polygon, so 10 corners.
constexpr int kClipPlaneCount = 7;
constexpr int kMaxFanTriangles = 3 + kClipPlaneCount - 2;

enum class ClipResult { Inside, Outside, Clipped };

// Where one vertex lies (Cohen-Sutherland outcodes, after Sutherland & Hodgman 1974): bit i
// for clip plane i it is outside of, then one bit per side of the view frustum (for trivial
// rejection only), and one for a NaN or infinite coordinate. Computed once per vertex, so a
// triangle is classified from its corners' codes by two bitwise operations.
using Outcode = std::uint16_t;
constexpr Outcode kClipPlaneBits = (1u << kClipPlaneCount) - 1;
constexpr Outcode kFrustumSideBits = 0xFu << kClipPlaneCount;
constexpr Outcode kNonFiniteBit = 1u << (kClipPlaneCount + 4);
Outcode outcode(const glm::vec4& v, const ClipPlanes& planes);

// Classifies a triangle from its corners' codes, without clipping it: Inside (no plane cuts
// it), Outside (all three vertices outside one plane, or outside one side of the view
// frustum) or Clipped (needs clip_polygon). A non-finite corner is the caller's to drop first.
inline ClipResult classify(Outcode a, Outcode b, Outcode c) {
    if ((a & b & c) & (kClipPlaneBits | kFrustumSideBits)) return ClipResult::Outside;
    return ((a | b | c) & kClipPlaneBits) ? ClipResult::Clipped : ClipResult::Inside;
}
inline ClipResult classify(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, const ClipPlanes& planes) {
    return classify(outcode(a, planes), outcode(b, planes), outcode(c, planes));
}

// Clips the polygon in scratch.in (varyings `count` floats each) against near, far and the
// guard band. The result is left in scratch.in; fewer than 3 vertices means nothing is left.
void clip_polygon(ClipScratch& scratch, int count, const ClipPlanes& planes);

}  // namespace tessera::raster
