#pragma once
// The vectorised visibility phase of the G-buffer's tile loop (raster/tile_visibility.hpp):
// for one triangle and its rows of a tile, the edge tests, the depth interpolation and the
// depth test, for W pixels at a time (8 on AVX-512, 4 on AVX2, 2 on SSE2: 64-bit lanes).
//
// It is the scalar loop's arithmetic lane by lane: the edge values are exact 64-bit integers
// (stepped from the row's first pixel, which is exact), converted to double and scaled by the
// same 1/area, the depth summed in the same order and rounded to float the same way. So a
// pixel passes or fails exactly as in the scalar loop, and stores the same depth.
#include <cstdint>

#include "simd/isa.hpp"

namespace tessera::simd {

// One triangle's rows of a tile (its bounding box there), rows loop included: one call per
// triangle and tile instead of one per row, and each row's first edge values by two exact
// integer adds instead of edge_value's products (the G-buffer at 720p on 1 thread: 0.98x,
// on the Cornell box and on the 1 M-triangle grid).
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

void resolve_rect(Isa isa, const CoverageRect& rect);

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
