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
#include "raster/row_run.hpp"
#include "raster/setup_list.hpp"
#include "simd/isa.hpp"

namespace tessera::simd {

// A tile's list of triangles (or a stretch of it) through the visibility phase in one call,
// each over its part of the tile (its bounding box there, rows loop included), in list order.
// One call per tile, where one per triangle wrote every triangle's terms to memory and
// dispatched it (the 1 M-triangle grid's tiles average 10 000 triangles of a pixel or two each).
// Each triangle's terms are made in registers (coverage_wide_isa.hpp: triangle_lanes), each
// row's first edge values by exact integer adds instead of edge_value's products (the
// G-buffer at 720p on 1 thread: 0.98x, on the Cornell box and on the 1 M-triangle grid).
struct CoverageList {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the tile, half-open
    std::span<const std::uint32_t> refs;  // the triangles, as SetupList references
    const raster::SetupList* triangles = nullptr;
    int depth_func = 0;              // 0: less, 1: greater, 2: always
    float* depth = nullptr;          // the depth buffer's pixel (0, 0)
    std::ptrdiff_t depth_stride = 0;
    std::uint32_t* owner = nullptr;  // the tile's owner entries, row-major from (x0, y0)
};

void resolve_list(Isa isa, const CoverageList& list);

// The shading phase's perspective-correct barycentrics for a row's runs of pixels, each of
// one triangle, as tile_visibility.hpp's shade_point computes them: b_k = double(edge_k) /
// area, p_k = b_k inv_w_k, w_k = float(p_k / (p_0 + p_1 + p_2)) (the division as 1.0 / sum,
// then a product, exactly as there). Run r's pixel x gets its weights at w[k][x - x0].
struct BarycentricRuns {
    const raster::SetupList* triangles = nullptr;
    std::span<const raster::RowRun> runs;
    int y = 0;         // the row
    int x0 = 0;        // the pixel at w[k][0]
    float* w[3] = {};  // out
};

void barycentrics_runs(Isa isa, const BarycentricRuns& runs);

}  // namespace tessera::simd
