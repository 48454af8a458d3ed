#pragma once
// The vectorised visibility phase of the G-buffer's tile loop (raster/tile_visibility.hpp):
// for one triangle and its rows of a tile, the edge tests, the depth interpolation and the
// depth test, for W pixels at a time (8 on AVX-512, 4 on AVX2, 2 on SSE2: 64-bit lanes).
//
// It is the scalar loop's arithmetic lane by lane: the edge values are exact 64-bit integers
// (stepped from the row's first pixel, which is exact), converted to double and scaled by the
// same 1/area, the depth summed in the same order and rounded to float the same way. So a
// pixel passes or fails exactly as in the scalar loop, and stores the same depth.
#include <algorithm>
#include <cstdint>
#include <span>

#include "raster/fixed_point.hpp"
#include "raster/setup_list.hpp"
#include "simd/isa.hpp"

namespace tessera::simd {

// One triangle's rows of a tile (its bounding box there), rows loop included, and each row's
// first edge values by two exact integer adds instead of edge_value's products (the G-buffer
// at 720p on 1 thread: 0.98x, on the Cornell box and on the 1 M-triangle grid).
struct CoverageRect {
    std::int64_t edge[3] = {};  // the three edge functions at the first row's first pixel centre
    std::int64_t step[3] = {};  // their change per pixel in x
    std::int64_t step_y[3] = {};  // and per row
    std::int64_t bias[3] = {};  // fill-rule bias (0 or -1)
    double inv_area = 0.0;      // 1.0 / twice the signed area
    float z[3] = {};            // window depth at the three corners
    int count = 0;              // pixels in each row
    int rows = 0;
    int depth_func = 0;         // 0: less, 1: greater, 2: always
    float* depth = nullptr;     // the depth buffer at the first row's first pixel
    std::ptrdiff_t depth_stride = 0;  // floats from one row of depth to the next
    std::uint32_t* owner = nullptr;  // the tile's owner entries at the first row's first pixel
    std::ptrdiff_t owner_stride = 0;
    std::uint32_t index = 0;    // written to owner where the fragment passes
};

// A tile's list of triangles (or a stretch of it) through the visibility phase in one call,
// each as the CoverageRect of its part of the tile (coverage_rect), in list order. One call per
// tile, where one per triangle wrote every triangle's CoverageRect to memory and dispatched
// it (the 1 M-triangle grid's tiles average 10 000 triangles of a pixel or two each).
struct CoverageList {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the tile, half-open
    std::span<const std::uint32_t> refs;  // the triangles, as SetupList references
    const raster::SetupList* triangles = nullptr;
    int depth_func = 0;              // as CoverageRect's
    float* depth = nullptr;          // the depth buffer's pixel (0, 0)
    std::ptrdiff_t depth_stride = 0;
    std::uint32_t* owner = nullptr;  // the tile's owner entries, row-major from (x0, y0)
};

void resolve_list(Isa isa, const CoverageList& list);

// Triangle t's part of the list's tile as the kernel tests it (false: it has none there).
inline bool coverage_rect(const CoverageList& l, const raster::SetupTriangle& t, std::uint32_t index, CoverageRect& r) {
    using raster::kHalfPixel, raster::kSubpixelScale;
    const int x0 = std::max<int>(t.min_x, l.x0), x1 = std::min<int>(t.max_x + 1, l.x1);
    const int y0 = std::max<int>(t.min_y, l.y0), y1 = std::min<int>(t.max_y + 1, l.y1);
    if (x0 >= x1 || y0 >= y1) return false;
    const std::int64_t px0 = x0 * kSubpixelScale + kHalfPixel, py0 = y0 * kSubpixelScale + kHalfPixel;
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        r.edge[i] = raster::edge_value(t, i, px0, py0);
        r.step[i] = -(t.y[b] - t.y[a]) * kSubpixelScale;  // edge_value's slope in x
        r.step_y[i] = (t.x[b] - t.x[a]) * kSubpixelScale;  // and in y
        r.bias[i] = t.bias[i], r.z[i] = t.z[i];
    }
    r.inv_area = 1.0 / static_cast<double>(t.area);
    r.count = x1 - x0, r.rows = y1 - y0;
    r.depth_func = l.depth_func;
    r.depth = l.depth + static_cast<std::ptrdiff_t>(y0) * l.depth_stride + x0;
    r.depth_stride = l.depth_stride;
    r.owner_stride = l.x1 - l.x0;
    r.owner = l.owner + static_cast<std::ptrdiff_t>(y0 - l.y0) * r.owner_stride + (x0 - l.x0);
    r.index = index;
    return true;
}

// The shading phase's perspective-correct barycentrics for a run of pixels of one triangle,
// as tile_visibility.hpp's shade_point computes them: b_k = double(edge_k) / area,
// p_k = b_k inv_w_k, w_k = float(p_k / (p_0 + p_1 + p_2)) (the division as 1.0 / sum, then a
// product, exactly as there).
struct BarycentricRow {
    std::int64_t edge[3] = {};  // at the run's first pixel centre
    std::int64_t step[3] = {};  // per pixel in x
    double inv_area = 0.0;
    float inv_w[3] = {};
    int count = 0;
    float* w[3] = {};           // out: count values each
};

void barycentrics_row(Isa isa, const BarycentricRow& row);

}  // namespace tessera::simd
