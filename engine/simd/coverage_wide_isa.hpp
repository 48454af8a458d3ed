#pragma once
// The body of the vectorised visibility row, included by each kernels_<isa>.cpp with W
// 64-bit lanes. Mirrors resolve_triangle in raster/tile_visibility.hpp.
#include <cstring>

#include "simd/coverage_wide.hpp"
#include "simd/lanes.hpp"

namespace tessera::simd {
namespace {

template <int W>
struct Wide64 {
    using I = I64<W>;
    using D = D64<W>;
    typedef float F __attribute__((vector_size(4 * W)));
    typedef std::int32_t I32 __attribute__((vector_size(4 * W)));
};

// 0, 1, ..., W-1 as 64-bit lanes.
template <int W>
inline typename Wide64<W>::I lanes64() {
    typename Wide64<W>::I lane{};
    for (int l = 0; l < W; ++l) lane[l] = l;
    return lane;
}

// The three edge functions at pixels x0 + lane (exact integer steps), and their step per W pixels.
template <int W>
inline void edges_at_lanes(const std::int64_t edge[3], const std::int64_t step[3], typename Wide64<W>::I lane,
                           typename Wide64<W>::I e[3], typename Wide64<W>::I step_w[3]) {
    for (int k = 0; k < 3; ++k) {
        e[k] = edge[k] + lane * step[k];
        step_w[k] = typename Wide64<W>::I{} + step[k] * W;
    }
}

// depth[l] = z[l] and owner[l] = index[l] where pass[l] is set (lanes below n only: pass is
// clear past the row's end): one masked store each where the instruction set has one.
template <class F, class I32>
inline void store_passed(float* depth, std::uint32_t* owner, F z, I32 index, I32 pass, int n) {
#if defined(__AVX2__)
    if constexpr (sizeof(F) == 32) {
        _mm256_maskstore_ps(depth, reinterpret_cast<__m256i>(pass), reinterpret_cast<__m256>(z));
        _mm256_maskstore_epi32(reinterpret_cast<int*>(owner), reinterpret_cast<__m256i>(pass), reinterpret_cast<__m256i>(index));
        return;
    }
    if constexpr (sizeof(F) == 16) {
        _mm_maskstore_ps(depth, reinterpret_cast<__m128i>(pass), reinterpret_cast<__m128>(z));
        _mm_maskstore_epi32(reinterpret_cast<int*>(owner), reinterpret_cast<__m128i>(pass), reinterpret_cast<__m128i>(index));
        return;
    }
#endif
    for (int l = 0; l < n; ++l)
        if (pass[l]) {
            depth[l] = z[l];
            owner[l] = static_cast<std::uint32_t>(index[l]);
        }
}

template <int W>
void resolve_rect_lanes(const CoverageRect& r) {
    using I = typename Wide64<W>::I;
    using D = typename Wide64<W>::D;
    using F = typename Wide64<W>::F;
    using I32 = typename Wide64<W>::I32;
    const I lane = lanes64<W>();
    I lane_step[3], step[3];
    const std::int64_t zero[3] = {0, 0, 0};
    edges_at_lanes<W>(zero, r.step, lane, lane_step, step);
    const double z0 = r.z[0], z1 = r.z[1], z2 = r.z[2];
    std::int64_t row_edge[3] = {r.edge[0], r.edge[1], r.edge[2]};
    for (int y = 0; y < r.rows; ++y) {
        // Each row's values from its exact first pixel (integer sums are exact).
        I e[3] = {row_edge[0] + lane_step[0], row_edge[1] + lane_step[1], row_edge[2] + lane_step[2]};
        float* depth = r.depth + y * r.depth_stride;
        std::uint32_t* owner = r.owner + y * r.owner_stride;
        for (int x = 0; x < r.count; x += W, e[0] += step[0], e[1] += step[1], e[2] += step[2]) {
            const I covered = ((e[0] + r.bias[0]) >= 0) & ((e[1] + r.bias[1]) >= 0) & ((e[2] + r.bias[2]) >= 0) & (lane < (r.count - x));
            if (!any(covered)) continue;
            const D b0 = __builtin_convertvector(e[0], D) * r.inv_area, b1 = __builtin_convertvector(e[1], D) * r.inv_area,
                    b2 = __builtin_convertvector(e[2], D) * r.inv_area;
            const F z = __builtin_convertvector(b0 * z0 + b1 * z1 + b2 * z2, F);
            const int n = r.count - x < W ? r.count - x : W;
            const F stored = load_first<F>(depth + x, n);
            I32 pass = __builtin_convertvector(covered, I32);
            if (r.depth_func == 0) pass &= z < stored;
            if (r.depth_func == 1) pass &= z > stored;
            store_passed(depth + x, owner + x, z, I32{} + static_cast<std::int32_t>(r.index), pass, n);
        }
        for (int k = 0; k < 3; ++k) row_edge[k] += r.step_y[k];
    }
}

template <int W>
void resolve_list_lanes(const CoverageList& l) {
    for (const std::uint32_t ref : l.refs) {
        CoverageRect r;
        if (coverage_rect(l, l.triangles->triangle(ref), ref, r)) resolve_rect_lanes<W>(r);
    }
}

template <int W>
void barycentrics_row_lanes(const BarycentricRow& r) {
    using I = typename Wide64<W>::I;
    using D = typename Wide64<W>::D;
    using F = typename Wide64<W>::F;
    I e[3], step[3];
    edges_at_lanes<W>(r.edge, r.step, lanes64<W>(), e, step);
    const double iw0 = r.inv_w[0], iw1 = r.inv_w[1], iw2 = r.inv_w[2];
    for (int x = 0; x < r.count; x += W, e[0] += step[0], e[1] += step[1], e[2] += step[2]) {
        const D p0 = __builtin_convertvector(e[0], D) * r.inv_area * iw0;
        const D p1 = __builtin_convertvector(e[1], D) * r.inv_area * iw1;
        const D p2 = __builtin_convertvector(e[2], D) * r.inv_area * iw2;
        const D inv = 1.0 / (p0 + p1 + p2);
        const F w[3] = {__builtin_convertvector(p0 * inv, F), __builtin_convertvector(p1 * inv, F),
                        __builtin_convertvector(p2 * inv, F)};
        const int n = r.count - x < W ? r.count - x : W;
        for (int k = 0; k < 3; ++k) store_first(r.w[k] + x, w[k], n);
    }
}

}  // namespace
}  // namespace tessera::simd
