#pragma once
// The per-tile loop in two phases, for passes whose fragment shader has no side effects
// beyond writing its own pixel (the G-buffer): first visibility, then shading.
//
//  1. Visibility: every triangle binned to the tile, in submission order, is tested for
//     coverage and depth exactly as rasterize_tile does, but a fragment that passes only
//     records which triangle now owns the pixel.
//  2. Shading: each pixel the tile covers runs the sink once, for its final owner, with the
//     barycentrics and varyings rasterize_tile would have computed for that fragment; each
//     run of pixels it does not cover runs `background(x, y, count)`, which writes the
//     targets' clear values there. The targets are thus written once per pixel, never
//     cleared first and then overwritten. On lanes, a row's runs of small triangles may be
//     shaded together (SpanSink), as a GPU packs several triangles' quads into one warp.
//
// The sink therefore sees exactly the last fragment rasterize_tile would have passed at each
// pixel, with the same bits, and never the fragments overdraw would have overwritten. This is
// the "visibility buffer" idea (Burns & Hunt 2013) confined to one tile, whose owner indices
// stay in cache. The integer edge values are recomputed from the pixel's coordinates, which
// gives the same values the incremental walk reaches (integer sums are exact).
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "raster/row_run.hpp"
#include "raster/tile_raster.hpp"
#include "raster/tile_size.hpp"
#include "simd/coverage_wide.hpp"

namespace tessera::raster {

// A run of pixels on one row that one triangle owns, with their perspective-correct weights
// (the bits shade_point would give).
struct FragmentRun {
    const SetupTriangle* triangle = nullptr;
    int x = 0, y = 0, count = 0;   // pixels x .. x + count - 1 of row y
    const float* w[3] = {};        // count weights each
    const float* depth = nullptr;  // the depth buffer at (x, y)
    const float* corners = nullptr;  // the triangle's corner varyings, 3 x varying count floats
};

// The most floats per pixel a span sink keeps of its inputs (its kSpanInputs), and where it
// keeps them: kSpanInputs arrays of `stride` floats each from `data`, pixel x + i at index i.
constexpr int kMaxSpanInputs = 24;
struct SpanScratch {
    float* data = nullptr;
    int stride = 0;
    int x = 0;  // the span's first pixel
};

// A sink that shades spans, on lanes: adjacent runs of a row whose triangles it lets share
// one (joins: the second may follow the first) are handed to add_run one by one, in order,
// each to put its interpolated inputs at its place in the scratch; then shade_span shades the
// span's pixels together, as a GPU packs the quads of several small triangles into one warp.
// A span of one run goes to shade_run instead, which interpolates in registers as it shades.
// On the 1 M-triangle grid a run is 2.6 pixels on average, and a span 25.
template <class Sink>
concept SpanSink = requires(const Sink& s, const FragmentRun& r, const SetupTriangle& t, const SpanScratch& scratch) {
    requires std::remove_cvref_t<Sink>::kSpanInputs <= kMaxSpanInputs;
    { s.joins(t, t) } -> std::same_as<bool>;
    s.shade_run(r);
    s.add_run(r, scratch);
    s.shade_span(scratch, t, 0, 0);  // the span's first triangle, row y, pixel count
};

// The perspective-correct fragment of triangle t at pixel (x, y), as rasterize_tile makes it
// (inv_area = 1.0 / t.area, as there).
inline Fragment shade_point(const SetupTriangle& t, double inv_area, int x, int y, float depth, const float* v,
                            std::size_t nv, float* interpolated) {
    const std::int64_t px = x * kSubpixelScale + kHalfPixel, py = y * kSubpixelScale + kHalfPixel;
    const double b0 = static_cast<double>(edge_value(t, 0, px, py)) * inv_area,
                 b1 = static_cast<double>(edge_value(t, 1, px, py)) * inv_area,
                 b2 = static_cast<double>(edge_value(t, 2, px, py)) * inv_area;
    const double p0 = b0 * t.inv_w[0], p1 = b1 * t.inv_w[1], p2 = b2 * t.inv_w[2];
    const double inv = 1.0 / (p0 + p1 + p2);
    const float w0 = static_cast<float>(p0 * inv), w1 = static_cast<float>(p1 * inv), w2 = static_cast<float>(p2 * inv);
    return make_fragment(t, x, y, depth, w0, w1, w2, v, nv, interpolated);
}

// Phase 1 for one triangle, one pixel at a time: coverage and depth test over its part of the
// tile; the pixels it wins get `owner` = index. `covers`, where given, is the fragment
// shader's own test (alpha MASK), asked of each fragment that passes the depth test, with the
// fragment shade_point makes. (The vectorised kernel, simd/coverage_wide.hpp, gives the same
// result for a triangle without one.)
template <class Covers>
void resolve_triangle(const TileRect& rect, const SetupTriangle& t, std::uint32_t index, DepthFunc depth_func,
                      ImageR32F& depth, std::uint32_t* owner, const Covers* covers, const float* v, std::size_t nv) {
    const int x0 = std::max<int>(t.min_x, rect.x0), x1 = std::min<int>(t.max_x + 1, rect.x1);
    const int y0 = std::max<int>(t.min_y, rect.y0), y1 = std::min<int>(t.max_y + 1, rect.y1);
    if (x0 >= x1 || y0 >= y1) return;
    const double inv_area = 1.0 / static_cast<double>(t.area);
    std::int64_t step[3];
    for (int i = 0; i < 3; ++i) step[i] = -(t.y[(i + 2) % 3] - t.y[(i + 1) % 3]) * kSubpixelScale;
    const int stride = rect.x1 - rect.x0;
    const std::int64_t px0 = x0 * kSubpixelScale + kHalfPixel;
    for (int y = y0; y < y1; ++y) {
        const std::int64_t py = y * kSubpixelScale + kHalfPixel;
        std::int64_t e[3] = {edge_value(t, 0, px0, py), edge_value(t, 1, px0, py), edge_value(t, 2, px0, py)};
        float* depth_row = &depth.at(0, y);
        std::uint32_t* owner_row = owner + static_cast<std::ptrdiff_t>(y - rect.y0) * stride - rect.x0;
        for (int x = x0; x < x1; ++x, e[0] += step[0], e[1] += step[1], e[2] += step[2]) {
            if ((e[0] + t.bias[0]) < 0 || (e[1] + t.bias[1]) < 0 || (e[2] + t.bias[2]) < 0) continue;
            const double b0 = static_cast<double>(e[0]) * inv_area, b1 = static_cast<double>(e[1]) * inv_area,
                         b2 = static_cast<double>(e[2]) * inv_area;
            const auto z = static_cast<float>(b0 * t.z[0] + b1 * t.z[1] + b2 * t.z[2]);
            float& stored = depth_row[x];
            if (depth_func == DepthFunc::Less && !(z < stored)) continue;
            if (depth_func == DepthFunc::Greater && !(z > stored)) continue;
            if (covers != nullptr) {
                float interpolated[kMaxVaryings];
                if (!(*covers)(shade_point(t, inv_area, x, y, z, v, nv, interpolated))) continue;
            }
            stored = z;
            owner_row[x] = index;
        }
    }
}

// What the shading phase keeps per thread for a row of `width` pixels: its runs, their corners,
// the runs' three barycentric weights per column and a span's inputs.
struct RowScratch {
    std::vector<RowRun> runs;
    std::vector<float> corners, weights, inputs;

    void reserve(int width, std::size_t varyings, int span_inputs) {
        const auto w = static_cast<std::size_t>(width);
        runs.reserve(w);
        corners.resize(w * 3 * varyings);
        weights.resize(3 * w);
        inputs.resize(static_cast<std::size_t>(span_inputs) * w);
    }
};

// What rasterize_tile_visible keeps per thread for tiles of size s: an owner index per pixel
// and a row's scratch (the thread_local vectors below).
constexpr std::uint64_t tile_scratch_bytes(TileSize s) {
    const std::uint64_t w = std::uint64_t(s.width);
    return sizeof(std::uint32_t) * w * std::uint64_t(s.height) + sizeof(RowRun) * w +
           (3 * kMaxVaryings + 3 + kMaxSpanInputs) * sizeof(float) * w;
}

// Phase 2 for one row, one pixel at a time (the scalar instantiation a debugger steps through).
template <class Background, class Sink>
void shade_row_pixels(const TileRect& rect, int y, const std::uint32_t* owner_row, const SetupList& triangles,
                      const ImageR32F& depth, Background& background, const Sink& sink) {
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    const auto nv = static_cast<std::size_t>(triangles.varying_count());
    float interpolated[kMaxVaryings], gathered[3 * kMaxVaryings];
    std::uint32_t last = kNone;
    double inv_area = 0.0;
    const float* v = nullptr;
    for (int x = rect.x0; x < rect.x1;) {
        const std::uint32_t index = owner_row[x - rect.x0];
        if (index == kNone) {
            int end = x + 1;
            while (end < rect.x1 && owner_row[end - rect.x0] == kNone) ++end;
            background(x, y, end - x);
            x = end;
            continue;
        }
        const SetupTriangle& t = triangles.triangle(index);
        if (index != last) last = index, inv_area = 1.0 / static_cast<double>(t.area), v = triangles.corners(index, t, gathered);
        sink(shade_point(t, inv_area, x, y, depth.at(x, y), v, nv, interpolated));
        ++x;
    }
}

// The first entry of row[from .. n) that is not `index` (n where none): four at a time where
// the instruction set compares four (SSE2, every x86-64). A pixel at a time, the loop's exit
// mispredicted once per run, 2.6 pixels on the 1 M-triangle grid.
inline int run_end(const std::uint32_t* row, int from, int n, std::uint32_t index) {
    int end = from;
#if defined(__SSE2__)
    const __m128i key = _mm_set1_epi32(static_cast<int>(index));
    for (; end + 4 <= n; end += 4) {
        const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + end));
        const int same = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(four, key)));
        if (same != 0xf) return end + __builtin_ctz(static_cast<unsigned>(~same));
    }
#endif
    while (end < n && row[end] == index) ++end;
    return end;
}

// The row's runs, each with its corners (the pixels nothing covers are written as background
// on the way). The corners are read from the draws' vertex outputs by index, a chain of
// dependent loads: fetched in a loop of their own, the runs' chains may overlap.
template <class Background>
void find_runs(const TileRect& rect, int y, const std::uint32_t* owner_row, const SetupList& triangles, Background& background,
               RowScratch& s) {
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    s.runs.clear();
    for (int x = rect.x0; x < rect.x1;) {
        const std::uint32_t index = owner_row[x - rect.x0];
        const int end = rect.x0 + run_end(owner_row, x + 1 - rect.x0, rect.x1 - rect.x0, index);
        if (index == kNone) background(x, y, end - x);
        else s.runs.push_back({index, x, end - x, nullptr});
        x = end;
    }
    const auto nv = static_cast<std::size_t>(triangles.varying_count());
    for (std::size_t r = 0; r < s.runs.size(); ++r) {
        RowRun& run = s.runs[r];
        run.corners = triangles.corners(run.index, triangles.triangle(run.index), s.corners.data() + r * 3 * nv);
    }
}

// The end of the span from run r: the runs after it that adjoin it and that the sink joins to
// it, where each is shorter than the shader's lanes (a longer one fills them on its own; on
// the Cornell box's large triangles, packing such runs made the G-buffer 1.06x slower).
template <class Sink>
std::size_t span_end(const std::vector<RowRun>& runs, std::size_t r, const SetupList& triangles, const Sink& sink, int lanes) {
    std::size_t end = r + 1;
    if (runs[r].count >= lanes) return end;
    const SetupTriangle& first = triangles.triangle(runs[r].index);
    while (end < runs.size() && runs[end].x == runs[end - 1].x + runs[end - 1].count && runs[end].count < lanes &&
           sink.joins(first, triangles.triangle(runs[end].index)))
        ++end;
    return end;
}

// Phase 2 for one row, on lanes: its runs, then each run's weights, handed to the sink run by
// run, or, where it shades spans, span by span.
template <class Background, class Sink>
void shade_row_runs(const TileRect& rect, int y, const std::uint32_t* owner_row, const SetupList& triangles,
                    const ImageR32F& depth, simd::Isa isa, Background& background, const Sink& sink, RowScratch& s) {
    find_runs(rect, y, owner_row, triangles, background, s);
    const auto stride = static_cast<std::size_t>(rect.x1 - rect.x0);
    float* const w[3] = {s.weights.data(), s.weights.data() + stride, s.weights.data() + 2 * stride};
    // Every run's weights at once, each at its pixels' places in the row: one call per row,
    // where one per run (2.6 pixels on the 1 M grid) built and dispatched its terms.
    simd::barycentrics_runs(isa, {&triangles, s.runs, y, rect.x0, {w[0], w[1], w[2]}});
    SpanScratch scratch{s.inputs.data(), rect.x1 - rect.x0, 0};
    for (std::size_t r = 0; r < s.runs.size();) {
        std::size_t end = r + 1;
        if constexpr (SpanSink<Sink>) end = span_end(s.runs, r, triangles, sink, simd::float_lanes(isa));
        scratch.x = s.runs[r].x;
        for (std::size_t k = r; k < end; ++k) {
            const RowRun& run = s.runs[k];
            const SetupTriangle& t = triangles.triangle(run.index);
            const std::size_t at = static_cast<std::size_t>(run.x - rect.x0);
            const FragmentRun fragments{&t, run.x, y, run.count, {w[0] + at, w[1] + at, w[2] + at}, &depth.at(run.x, y), run.corners};
            if constexpr (SpanSink<Sink>) {
                if (end == r + 1) sink.shade_run(fragments);
                else sink.add_run(fragments, scratch);
            } else {
                float interpolated[kMaxVaryings];
                for (int i = 0; i < run.count; ++i)
                    sink(make_fragment(t, run.x + i, y, depth.at(run.x + i, y), fragments.w[0][i], fragments.w[1][i], fragments.w[2][i], run.corners,
                                       static_cast<std::size_t>(triangles.varying_count()), interpolated));
            }
        }
        if constexpr (SpanSink<Sink>)
            if (end > r + 1)
                sink.shade_span(scratch, triangles.triangle(s.runs[r].index), y, s.runs[end - 1].x + s.runs[end - 1].count - scratch.x);
        r = end;
    }
}

template <class Background, class Sink>
void rasterize_tile_visible(const TileRect& rect, std::span<const std::uint32_t> list, const SetupList& triangles, DepthFunc depth_func, ImageR32F& depth, const simd::Isa* isa,
                            Background&& background, Sink&& sink) {
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    const int stride = rect.x1 - rect.x0;
    thread_local std::vector<std::uint32_t> owner;
    owner.assign(static_cast<std::size_t>(stride) * static_cast<std::size_t>(rect.y1 - rect.y0), kNone);
    const auto nv = static_cast<std::size_t>(triangles.varying_count());
    const auto test = [&sink](const Fragment& f) { return covers(sink, f); };
    float gathered[3 * kMaxVaryings];  // the corners of the triangle at hand (SetupList::corners)
    simd::CoverageList lanes{rect.x0, rect.y0, rect.x1, rect.y1, list, &triangles,
                             depth_func == DepthFunc::Less ? 0 : (depth_func == DepthFunc::Greater ? 1 : 2),
                             depth.data(), depth.width(), owner.data()};
    if (isa && !may_test_coverage(sink)) {
        simd::resolve_list(*isa, lanes);  // the whole list in one call
    } else {
        for (std::size_t i = 0; i < list.size(); ++i) {
            const SetupTriangle& t = triangles.triangle(list[i]);
            // Only a fragment shader's own coverage test reads the corners before shading.
            const bool tested = tests_coverage(sink, t.draw);
            if (isa && !tested) lanes.refs = list.subspan(i, 1), simd::resolve_list(*isa, lanes);
            else resolve_triangle(rect, t, list[i], depth_func, depth, owner.data(), tested ? &test : nullptr,
                                  tested ? triangles.corners(list[i], t, gathered) : nullptr, nv);
        }
    }

    thread_local RowScratch scratch;
    if (isa) {
        int span_inputs = 0;
        if constexpr (SpanSink<Sink>) span_inputs = std::remove_cvref_t<Sink>::kSpanInputs;
        scratch.reserve(stride, nv, span_inputs);
    }
    for (int y = rect.y0; y < rect.y1; ++y) {
        const std::uint32_t* owner_row = owner.data() + static_cast<std::ptrdiff_t>(y - rect.y0) * stride;
        if (isa) shade_row_runs(rect, y, owner_row, triangles, depth, *isa, background, sink, scratch);
        else shade_row_pixels(rect, y, owner_row, triangles, depth, background, sink);
    }
}

}  // namespace tessera::raster
