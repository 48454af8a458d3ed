#pragma once
// set_up_batch's body over Int: std::int64_t, one triangle at a time (setup_batch.cpp), or
// simd::I64<W>, W at a time (each simd/kernels_<isa>.cpp, with its kLanes64).
#include <cstddef>
#include <cstdint>

#include "raster/setup_batch.hpp"
#include "raster/setup_list.hpp"
#include "raster/setup_terms.hpp"
#include "simd/lanes.hpp"

namespace tessera::raster {
inline namespace TESSERA_ISA_NAMESPACE {

// One lane's terms, as set_up_terms<std::int64_t> gives them for that lane's triangle.
template <class Int>
inline SetupTerms<std::int64_t> lane_terms(const SetupTerms<Int>& s, int l) {
    if constexpr (simd::kLanesOf64<Int> == 1) {
        return (void)l, s;
    } else {
        SetupTerms<std::int64_t> o;
        o.result = s.result[l], o.area = s.area[l];
        o.swap = s.swap[l] != 0, o.front_facing = s.front_facing[l] != 0;
        o.x0 = s.x0[l], o.x1 = s.x1[l], o.y0 = s.y0[l], o.y1 = s.y1[l];
        for (int i = 0; i < 3; ++i) o.top_left[i] = s.top_left[i][l] != 0;
        return o;
    }
}

template <class Int>
SetupBatchCount set_up_batch_lanes(const SetupBatch& b, SetupTriangle* out) {
    constexpr int W = simd::kLanesOf64<Int>;
    SetupBatchCount n;
    for (int first = 0; first < b.count; first += W) {
        // Lane l holds primitive first + l; lanes past the batch's end repeat its last one.
        // (Loaded one by one: AVX-512's and AVX2's gathers made this setup 1.06x slower, step 31.)
        std::uint32_t vertex[3][W];
        std::int64_t x[3][W], y[3][W];
        for (int l = 0; l < W; ++l) {
            const std::size_t prim = b.primitives[first + l < b.count ? first + l : b.count - 1];
            for (int k = 0; k < 3; ++k) {
                vertex[k][l] = b.indices[3 * prim + static_cast<std::size_t>(k)];
                x[k][l] = b.window[vertex[k][l]].x, y[k][l] = b.window[vertex[k][l]].y;
            }
        }
        Point<Int> p[3];
        for (int k = 0; k < 3; ++k) p[k] = {simd::from_lanes<Int>(x[k]), simd::from_lanes<Int>(y[k])};
        const SetupTerms<Int> s = set_up_terms(p[0], p[1], p[2], b.viewport, b.cull, b.front);
        for (int l = 0; l < W && first + l < b.count; ++l) {
            const auto result = static_cast<SetupResult>(simd::lane(s.result, l));
            if (result == SetupResult::ZeroArea || result == SetupResult::BackFacing) ++n.culled;
            if (result != SetupResult::Ok) continue;
            const SetupTerms<std::int64_t> one = lane_terms(s, l);
            SetupTriangle& t = out[n.kept++];
            int order[3];
            write_set_up(one, b.window[vertex[0][l]], b.window[vertex[1][l]], b.window[vertex[2][l]], t, order);
            // An unclipped triangle's corners are fetched from its draw by index (setup_list.hpp).
            t.corners = b.source | (one.swap ? kSwappedCorners : 0);
            t.draw = b.draw;
            t.primitive = b.primitives[first + l];
        }
    }
    return n;
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::raster
