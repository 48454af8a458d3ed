#pragma once
// An exact reference rasterizer for the tests, written independently of the engine's tile
// loop: vertices snapped to 16.8 fixed point exactly as the engine's contract says
// (round-to-nearest of window * 256, window y down), then every pixel centre tested with
// 128-bit integer edge functions and the top-left rule. No increments, no tiles, no floats
// after snapping.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "core/thread_pool.hpp"
#include "raster/rasterizer.hpp"

namespace tessera::test {

struct Snapped {
    std::int64_t x[3], y[3];
};

inline Snapped snap_triangle(const glm::vec4 v[3], int w, int h) {
    Snapped s;
    for (int i = 0; i < 3; ++i) {
        const double iw = 1.0 / static_cast<double>(v[i].w);
        s.x[i] = static_cast<std::int64_t>(std::nearbyint((v[i].x * iw * 0.5 + 0.5) * w * 256.0));
        s.y[i] = static_cast<std::int64_t>(std::nearbyint((0.5 - v[i].y * iw * 0.5) * h * 256.0));
    }
    return s;
}

// Pixel indices (y * w + x) whose centres the snapped triangle covers, ascending.
// `cull_back`: drop triangles that are clockwise in NDC.
inline std::vector<std::uint32_t> reference_coverage(const Snapped& s, int w, int h, bool cull_back = false) {
    __extension__ typedef __int128 i128;  // GCC/Clang: exact products of 2^31-sized terms
    std::int64_t X[3] = {s.x[0], s.x[1], s.x[2]}, Y[3] = {s.y[0], s.y[1], s.y[2]};
    const i128 area = i128(X[1] - X[0]) * (Y[2] - Y[0]) - i128(Y[1] - Y[0]) * (X[2] - X[0]);
    std::vector<std::uint32_t> out;
    if (area == 0) return out;
    if (cull_back && area > 0) return out;  // y-down: counter-clockwise in NDC has area < 0
    if (area < 0) {
        std::swap(X[1], X[2]);
        std::swap(Y[1], Y[2]);
    }
    const std::int64_t minx = std::max<std::int64_t>(0, (*std::min_element(X, X + 3) - 128) / 256 - 1);
    const std::int64_t maxx = std::min<std::int64_t>(w - 1, (*std::max_element(X, X + 3)) / 256 + 1);
    const std::int64_t miny = std::max<std::int64_t>(0, (*std::min_element(Y, Y + 3) - 128) / 256 - 1);
    const std::int64_t maxy = std::min<std::int64_t>(h - 1, (*std::max_element(Y, Y + 3)) / 256 + 1);
    for (std::int64_t py = miny; py <= maxy; ++py)
        for (std::int64_t px = minx; px <= maxx; ++px) {
            const std::int64_t cx = 256 * px + 128, cy = 256 * py + 128;
            bool inside = true;
            for (int e = 0; e < 3 && inside; ++e) {
                const int a = (e + 1) % 3, b = (e + 2) % 3;
                const std::int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
                const i128 E = i128(dx) * (cy - Y[a]) - i128(dy) * (cx - X[a]);
                const bool top_left = dy < 0 || (dy == 0 && dx > 0);
                inside = E > 0 || (E == 0 && top_left);
            }
            if (inside) out.push_back(static_cast<std::uint32_t>(py * w + px));
        }
    return out;
}

// Rasterizes many triangles with the engine in one frame and returns each one's coverage.
// Triangle t is drawn nearer than triangle t - 1, so the depth test never hides a fragment;
// every triangle is its own draw, so Fragment::draw tells which one a fragment came from.
inline std::vector<std::vector<std::uint32_t>> engine_coverage(const std::vector<glm::vec4>& tris, int w, int h,
                                                               int tile, unsigned threads,
                                                               raster::CullMode cull = raster::CullMode::None) {
    ThreadPool pool(threads);
    raster::Rasterizer r({w, h}, tile, 0, pool);
    const std::size_t n = tris.size() / 3;
    const std::vector<float> no_varyings;
    const std::vector<std::uint32_t> idx{0, 1, 2};
    for (std::size_t t = 0; t < n; ++t) {
        std::vector<glm::vec4> v(tris.begin() + static_cast<std::ptrdiff_t>(3 * t),
                                 tris.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
        const float z = 0.999f - 1.998f * static_cast<float>(t) / static_cast<float>(n);
        for (auto& p : v) p.z = z * p.w;
        r.draw(static_cast<std::uint32_t>(t), {v, no_varyings, idx, cull});
    }
    ImageR32F depth(w, h, 1.0f);
    // Tiles write disjoint pixels, but several tiles may append to one triangle's list: one
    // list per (triangle, tile) would be exact; a per-pixel owner array is simpler.
    std::vector<std::vector<std::uint32_t>> hits_by_pixel(static_cast<std::size_t>(w) * h);
    r.execute(depth, [&](const raster::Fragment& f) {
        hits_by_pixel[static_cast<std::size_t>(f.y) * w + f.x].push_back(f.draw);
    });
    std::vector<std::vector<std::uint32_t>> cover(n);
    for (std::size_t p = 0; p < hits_by_pixel.size(); ++p)
        for (std::uint32_t t : hits_by_pixel[p]) cover[t].push_back(static_cast<std::uint32_t>(p));
    return cover;
}

}  // namespace tessera::test
