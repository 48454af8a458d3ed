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
//     targets' clear values there. The
//     targets are thus written once per pixel, never cleared first and then overwritten.
//
// The sink therefore sees exactly the last fragment rasterize_tile would have passed at each
// pixel, with the same bits, and never the fragments overdraw would have overwritten. This is
// the "visibility buffer" idea (Burns & Hunt 2013) confined to one tile, whose owner indices
// stay in cache. The integer edge values are recomputed from the pixel's coordinates, which
// gives the same values the incremental walk reaches (integer sums are exact).
#include <concepts>
#include <cstdint>
#include <limits>
#include <vector>

#include "raster/tile_raster.hpp"
#include "raster/tile_size.hpp"
#include "simd/coverage_wide.hpp"

namespace tessera::raster {

// A run of pixels on one row that one triangle owns, with their perspective-correct weights
// (the bits shade_point would give), for a sink that shades a whole run at once.
struct FragmentRun {
    const SetupTriangle* triangle = nullptr;
    int x = 0, y = 0, count = 0;   // pixels x .. x + count - 1 of row y
    const float* w[3] = {};        // count weights each
    const float* depth = nullptr;  // the depth buffer at (x, y)
    const float* corners = nullptr;  // the triangle's corner varyings, 3 x varying count floats
};

// A sink that may take whole runs: shade_run returns false to have the run shaded pixel by
// pixel instead (e.g. a draw the run shader does not handle).
template <class Sink>
concept RunSink = requires(const Sink& s, const FragmentRun& r) {
    { s.shade_run(r) } -> std::same_as<bool>;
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

// Phase 1 for one triangle: coverage and depth test over its part of the tile; the pixels it
// wins get `owner` = index. With an instruction set, its rows run vectorised, in one call
// (simd/coverage_wide.hpp), with the same result. `covers`, where given, is the fragment
// shader's own test (alpha MASK), asked of each fragment that passes the depth test, with the
// fragment shade_point makes; such a triangle runs one pixel at a time.
template <class Covers>
void resolve_triangle(const TileRect& rect, const SetupTriangle& t, std::uint32_t index, DepthFunc depth_func,
                      ImageR32F& depth, std::uint32_t* owner, const simd::Isa* isa, const Covers* covers, const float* v,
                      std::size_t nv) {
    const int x0 = std::max<int>(t.min_x, rect.x0), x1 = std::min<int>(t.max_x + 1, rect.x1);
    const int y0 = std::max<int>(t.min_y, rect.y0), y1 = std::min<int>(t.max_y + 1, rect.y1);
    if (x0 >= x1 || y0 >= y1) return;
    const double inv_area = 1.0 / static_cast<double>(t.area);
    std::int64_t step[3];
    for (int i = 0; i < 3; ++i) step[i] = -(t.y[(i + 2) % 3] - t.y[(i + 1) % 3]) * kSubpixelScale;
    const int stride = rect.x1 - rect.x0;
    const std::int64_t px0 = x0 * kSubpixelScale + kHalfPixel;
    if (isa && covers == nullptr) {
        simd::CoverageRect r;
        const std::int64_t py0 = y0 * kSubpixelScale + kHalfPixel;
        for (int i = 0; i < 3; ++i) {
            r.edge[i] = edge_value(t, i, px0, py0), r.step[i] = step[i], r.bias[i] = t.bias[i], r.z[i] = t.z[i];
            r.step_y[i] = (t.x[(i + 2) % 3] - t.x[(i + 1) % 3]) * kSubpixelScale;  // edge_value's slope in y
        }
        r.inv_area = inv_area;
        r.count = x1 - x0;
        r.rows = y1 - y0;
        r.depth_func = depth_func == DepthFunc::Less ? 0 : (depth_func == DepthFunc::Greater ? 1 : 2);
        r.depth = &depth.at(x0, y0);
        r.depth_stride = depth.width();
        r.owner = owner + static_cast<std::ptrdiff_t>(y0 - rect.y0) * stride + (x0 - rect.x0);
        r.owner_stride = stride;
        r.index = index;
        simd::resolve_rect(*isa, r);
        return;
    }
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

// What rasterize_tile_visible keeps per thread for tiles of size s: an owner index per pixel
// and the row's three barycentric weights per column (the thread_local vectors below).
constexpr std::uint64_t tile_scratch_bytes(TileSize s) {
    return sizeof(std::uint32_t) * std::uint64_t(s.width) * std::uint64_t(s.height) + 3 * sizeof(float) * std::uint64_t(s.width);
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
    for (const std::uint32_t index : list) {
        const SetupTriangle& t = triangles.triangle(index);
        // Only a fragment shader's own coverage test reads the corners before shading.
        const bool tested = tests_coverage(sink, t.draw);
        resolve_triangle(rect, t, index, depth_func, depth, owner.data(), isa, tested ? &test : nullptr,
                         tested ? triangles.corners(index, t, gathered) : nullptr, nv);
    }

    float interpolated[kMaxVaryings];
    std::uint32_t last = kNone;
    double inv_area = 0.0;
    const float* v = nullptr;
    thread_local std::vector<float> weights;
    weights.resize(3 * static_cast<std::size_t>(stride));
    for (int y = rect.y0; y < rect.y1; ++y) {
        const std::uint32_t* owner_row = owner.data() + static_cast<std::ptrdiff_t>(y - rect.y0) * stride;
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
            if (!isa) {
                sink(shade_point(t, inv_area, x, y, depth.at(x, y), v, nv, interpolated));
                ++x;
                continue;
            }
            // The run of pixels this triangle owns: its weights on vectors, then one sink call each.
            int end = x + 1;
            while (end < rect.x1 && owner_row[end - rect.x0] == index) ++end;
            simd::BarycentricRow row;
            const std::int64_t px = x * kSubpixelScale + kHalfPixel, py = y * kSubpixelScale + kHalfPixel;
            for (int k = 0; k < 3; ++k) {
                row.edge[k] = edge_value(t, k, px, py);
                row.step[k] = -(t.y[(k + 2) % 3] - t.y[(k + 1) % 3]) * kSubpixelScale;
                row.inv_w[k] = t.inv_w[k];
                row.w[k] = weights.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(stride);
            }
            row.inv_area = inv_area;
            row.count = end - x;
            simd::barycentrics_row(*isa, row);
            if constexpr (RunSink<Sink>) {
                const FragmentRun run{&t, x, y, row.count, {row.w[0], row.w[1], row.w[2]}, &depth.at(x, y), v};
                if (sink.shade_run(run)) {
                    x = end;
                    continue;
                }
            }
            for (int i = 0; i < row.count; ++i)
                sink(make_fragment(t, x + i, y, depth.at(x + i, y), row.w[0][i], row.w[1][i], row.w[2][i], v, nv, interpolated));
            x = end;
        }
    }
}

}  // namespace tessera::raster
