#pragma once
// The front end's per-vertex work for a run of one draw's vertices: each vertex's outcode and,
// where it is inside every clip plane, its window vertex (corner_terms.hpp), W vertices at a
// time on 64-bit lanes, or one at a time on the scalar path (--threads 0, --scalar-shaders,
// --break-pixel). Both give every vertex the same bits.
#include <cstddef>
#include <optional>

#include <glm/vec4.hpp>

#include "raster/clipper.hpp"
#include "raster/setup.hpp"
#include "simd/isa.hpp"

namespace tessera::raster {

// A vertex inside every clip plane that to_window still refuses. The guard band admits none;
// the bit keeps setup's rule as it was per triangle: such a triangle has zero area.
constexpr Outcode kUnsnappableBit = kNonFiniteBit << 1;
static_assert((kUnsnappableBit & (kClipPlaneBits | kFrustumSideBits | kNonFiniteBit)) == 0);

struct CornerRun {
    const glm::vec4* clip = nullptr;  // n clip-space vertices
    std::size_t n = 0;
    ClipPlanes planes;
    Viewport viewport;
    Outcode* codes = nullptr;        // out: n outcodes (with kUnsnappableBit)
    WindowVertex* window = nullptr;  // out: the window vertices of those inside every clip plane
};

void set_up_corners(std::optional<simd::Isa> isa, const CornerRun& run);

}  // namespace tessera::raster
