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

// Triangle t's three edge functions at the pixel centres (px + lane pixels, py), exact
// integers (the first by edge_value, the others by its slope), and their step per W pixels.
template <int W>
inline void edges_at_lanes(const raster::SetupTriangle& t, std::int64_t px, std::int64_t py, typename Wide64<W>::I (&e)[3],
                           typename Wide64<W>::I (&step_w)[3]) {
    using I = typename Wide64<W>::I;
    const I lane = lanes64<W>();
    for (int k = 0; k < 3; ++k) {
        const std::int64_t step_x = std::int64_t{t.y[(k + 1) % 3] - t.y[(k + 2) % 3]} * raster::kSubpixelScale;  // edge_value's slope
        e[k] = raster::edge_value(t, k, px, py) + lane * step_x;
        step_w[k] = I{} + step_x * W;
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

// One triangle's constants on lanes, for the W pixels x0 + lane of a row: its three edge
// functions' steps per row and per W pixels, the threshold each must reach (the fill rule's
// bias as a bound: e + bias >= 0 is e >= -bias) and the depth plane's terms.
template <int W>
struct TriangleLanes {
    typename Wide64<W>::I step_y[3], step_w[3], inside[3];
    typename Wide64<W>::D inv_area, z[3];
};

// Triangle t's constants, and its edge functions at pixels (x0 + lane, y0) in e (exact
// integers: the row's first pixel by edge_value, the others by its slope).
template <int W>
inline void triangle_lanes(const raster::SetupTriangle& t, int x0, int y0, typename Wide64<W>::I (&e)[3], TriangleLanes<W>& v) {
    using raster::kHalfPixel, raster::kSubpixelScale;
    using I = typename Wide64<W>::I;
    using D = typename Wide64<W>::D;
    edges_at_lanes<W>(t, x0 * kSubpixelScale + kHalfPixel, y0 * kSubpixelScale + kHalfPixel, e, v.step_w);
    for (int k = 0; k < 3; ++k) {
        v.step_y[k] = I{} + std::int64_t{t.x[(k + 2) % 3] - t.x[(k + 1) % 3]} * kSubpixelScale;  // edge_value's slope in y
        v.inside[k] = I{} - t.bias[k];
        v.z[k] = D{} + static_cast<double>(t.z[k]);
    }
    v.inv_area = D{} + 1.0 / static_cast<double>(t.area);
}

// Which of W pixels the triangle covers: every edge function at its bound (the fill rule),
// and the lane before the row's end (live).
template <int W>
inline typename Wide64<W>::I covered_lanes(const TriangleLanes<W>& t, const typename Wide64<W>::I (&e)[3], typename Wide64<W>::I live) {
    return (e[0] >= t.inside[0]) & (e[1] >= t.inside[1]) & (e[2] >= t.inside[2]) & live;
}

// W pixels of a row: the edge tests, the depth interpolation (the scalar loop's order, so
// the same bits) and the depth test, and the stores where a pixel passes. Lanes at or past
// n (the row's end) are neither covered, read nor written.
template <int W, int DepthFunc>
inline void resolve_vector(const TriangleLanes<W>& t, const typename Wide64<W>::I (&e)[3], typename Wide64<W>::I live,
                           float* depth, std::uint32_t* owner, typename Wide64<W>::I32 index, int n) {
    using D = typename Wide64<W>::D;
    using F = typename Wide64<W>::F;
    using I32 = typename Wide64<W>::I32;
    const auto covered = covered_lanes<W>(t, e, live);
    const D b0 = __builtin_convertvector(e[0], D) * t.inv_area, b1 = __builtin_convertvector(e[1], D) * t.inv_area,
            b2 = __builtin_convertvector(e[2], D) * t.inv_area;
    const F z = __builtin_convertvector(b0 * t.z[0] + b1 * t.z[1] + b2 * t.z[2], F);
    const F stored = load_first<F>(depth, n);
    I32 pass = __builtin_convertvector(covered, I32);
    if constexpr (DepthFunc == 0) pass &= z < stored;
    if constexpr (DepthFunc == 1) pass &= z > stored;
    store_passed(depth, owner, z, index, pass, n);
}

// The list's triangles, each over its rows of the tile. Most of the 1 M-triangle grid's
// triangles span at most W pixels of each row (one vector), so that case tests no vector for
// being empty: the branch, mispredicted on rows a sliver misses, cost more than the vector's
// work (the G-buffer on 1 thread: 0.93x).
template <int W, int DepthFunc>
void resolve_list_depth(const CoverageList& l) {
    using I = typename Wide64<W>::I;
    using I32 = typename Wide64<W>::I32;
    const I lane = lanes64<W>();
    const std::ptrdiff_t owner_stride = l.x1 - l.x0;
    const std::size_t count = l.refs.size();
    for (std::size_t i = 0; i < count; ++i) {
        // The triangles are read in list order, far apart in memory on a large scene: fetch
        // ahead (both ends of the 80 bytes, which may span two cache lines).
        if (i + 16 < count) {
            const raster::SetupTriangle& ahead = l.triangles->triangle(l.refs[i + 16]);
            __builtin_prefetch(&ahead.area), __builtin_prefetch(&ahead.min_x);
        }
        const std::uint32_t ref = l.refs[i];
        const raster::SetupTriangle& t = l.triangles->triangle(ref);
        const int x0 = std::max<int>(t.min_x, l.x0), x1 = std::min<int>(t.max_x + 1, l.x1);
        const int y0 = std::max<int>(t.min_y, l.y0), y1 = std::min<int>(t.max_y + 1, l.y1);
        if (x0 >= x1 || y0 >= y1) continue;
        TriangleLanes<W> v;
        I e[3];
        triangle_lanes<W>(t, x0, y0, e, v);
        const int n = x1 - x0;
        const I32 index = I32{} + static_cast<std::int32_t>(ref);
        float* depth = l.depth + static_cast<std::ptrdiff_t>(y0) * l.depth_stride + x0;
        std::uint32_t* owner = l.owner + static_cast<std::ptrdiff_t>(y0 - l.y0) * owner_stride + (x0 - l.x0);
        if (n <= W) {
            const I live = lane < n;
            for (int y = y0; y < y1; ++y, depth += l.depth_stride, owner += owner_stride) {
                resolve_vector<W, DepthFunc>(v, e, live, depth, owner, index, n);
                for (int k = 0; k < 3; ++k) e[k] += v.step_y[k];
            }
            continue;
        }
        for (int y = y0; y < y1; ++y, depth += l.depth_stride, owner += owner_stride) {
            I ex[3] = {e[0], e[1], e[2]};
            for (int x = 0; x < n; x += W) {
                const I live = lane < (n - x);
                if (any(covered_lanes<W>(v, ex, live))) resolve_vector<W, DepthFunc>(v, ex, live, depth + x, owner + x, index, n - x < W ? n - x : W);
                for (int k = 0; k < 3; ++k) ex[k] += v.step_w[k];
            }
            for (int k = 0; k < 3; ++k) e[k] += v.step_y[k];
        }
    }
}

template <int W>
void resolve_list_lanes(const CoverageList& l) {
    if (l.depth_func == 0) resolve_list_depth<W, 0>(l);
    else if (l.depth_func == 1) resolve_list_depth<W, 1>(l);
    else resolve_list_depth<W, 2>(l);
}

template <int W>
void barycentrics_runs_lanes(const BarycentricRuns& r) {
    using raster::kHalfPixel, raster::kSubpixelScale;
    using I = typename Wide64<W>::I;
    using D = typename Wide64<W>::D;
    using F = typename Wide64<W>::F;
    const std::int64_t py = r.y * kSubpixelScale + kHalfPixel;
    for (const raster::RowRun& run : r.runs) {
        const raster::SetupTriangle& t = r.triangles->triangle(run.index);
        I e[3], step[3];
        edges_at_lanes<W>(t, run.x * kSubpixelScale + kHalfPixel, py, e, step);
        const double inv_area = 1.0 / static_cast<double>(t.area);
        const double iw0 = t.inv_w[0], iw1 = t.inv_w[1], iw2 = t.inv_w[2];
        float* const w[3] = {r.w[0] + (run.x - r.x0), r.w[1] + (run.x - r.x0), r.w[2] + (run.x - r.x0)};
        for (int x = 0; x < run.count; x += W, e[0] += step[0], e[1] += step[1], e[2] += step[2]) {
            const D p0 = __builtin_convertvector(e[0], D) * inv_area * iw0;
            const D p1 = __builtin_convertvector(e[1], D) * inv_area * iw1;
            const D p2 = __builtin_convertvector(e[2], D) * inv_area * iw2;
            const D inv = 1.0 / (p0 + p1 + p2);
            const F q[3] = {__builtin_convertvector(p0 * inv, F), __builtin_convertvector(p1 * inv, F),
                            __builtin_convertvector(p2 * inv, F)};
            const int n = run.count - x < W ? run.count - x : W;
            for (int k = 0; k < 3; ++k) store_first(w[k] + x, q[k], n);
        }
    }
}

}  // namespace
}  // namespace tessera::simd
