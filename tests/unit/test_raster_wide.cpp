// The G-buffer's vectorised visibility phase (simd/coverage_wide) against the scalar one
// (raster/tile_visibility.hpp): the same depth buffer bit for bit, and the same fragments
// (pixel, triangle, barycentrics) handed to the shader, for thousands of random triangles
// (slivers, sub-pixel, huge, both windings, overlapping) and every depth function.
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "raster/setup.hpp"
#include "raster/tile_visibility.hpp"
#include "simd/stream.hpp"

namespace tessera {
namespace {

struct Shaded {
    int x, y;
    std::uint32_t primitive;
    float depth, w0, w1, w2;
};

std::vector<raster::SetupTriangle> random_triangles(const raster::Viewport& vp, int count, std::uint64_t seed) {
    Pcg32 rng(seed);
    std::vector<raster::SetupTriangle> out;
    auto coord = [&](float scale) { return (rng.next_float() * 2.0f - 1.0f) * scale; };
    while (static_cast<int>(out.size()) < count) {
        const int kind = static_cast<int>(rng.next_u32() % 4);
        const float scale = kind == 0 ? 0.02f : (kind == 1 ? 1.2f : (kind == 2 ? 8.0f : 0.3f));
        const glm::vec4 c(coord(1.0f), coord(1.0f), rng.next_float() * 2.0f - 1.0f, 1.0f);
        glm::vec4 v[3];
        for (auto& p : v) {
            const float w = 0.5f + 2.0f * rng.next_float();
            p = glm::vec4((c.x + coord(scale)) * w, (c.y + coord(scale * (kind == 3 ? 0.01f : 1.0f))) * w,
                          (rng.next_float() * 1.8f - 0.9f) * w, w);
        }
        if (rng.next_u32() % 3 == 0) {
            // Vertices on pixel centres or corners, w = 1: edges through pixel centres, where
            // the fill rule alone decides (edge value exactly 0).
            const float offset = rng.next_u32() % 2 ? 0.5f : 0.0f;
            for (auto& p : v) {
                const float px = static_cast<float>(rng.next_u32() % static_cast<std::uint32_t>(vp.width)) + offset;
                const float py = static_cast<float>(rng.next_u32() % static_cast<std::uint32_t>(vp.height)) + offset;
                p = glm::vec4(px / vp.width * 2.0f - 1.0f, 1.0f - py / vp.height * 2.0f, rng.next_float() * 1.8f - 0.9f, 1.0f);
            }
        }
        raster::SetupTriangle t;
        int order[3];
        if (raster::setup_triangle(v[0], v[1], v[2], vp, raster::CullMode::None, raster::FrontFace::CounterClockwise, t, order) != raster::SetupResult::Ok) continue;
        t.primitive = static_cast<std::uint32_t>(out.size());
        t.corners = 0;
        out.push_back(t);
    }
    return out;
}

std::tuple<ImageR32F, std::vector<Shaded>> run(const std::vector<raster::SetupTriangle>& tris, const raster::TileRect& rect,
                                                 int width, int height, raster::DepthFunc func, const simd::Isa* isa) {
    ImageR32F depth(width, height, func == raster::DepthFunc::Greater ? 0.0f : 1.0f);
    const raster::SetupList setup = raster::SetupList::of(tris, 100);  // several blocks
    std::vector<std::uint32_t> list(tris.size());
    for (std::size_t i = 0; i < list.size(); ++i) list[i] = raster::SetupList::reference(i / 100, i % 100);
    std::vector<Shaded> shaded;
    raster::rasterize_tile_visible(rect, list, setup, func, depth, isa, [](int, int, int) {},
                                   [&](const raster::Fragment& f) {
                                       shaded.push_back({f.x, f.y, f.primitive, f.depth, f.barycentric[0], f.barycentric[1],
                                                         f.barycentric[2]});
                                   });
    return {std::move(depth), std::move(shaded)};
}

TEST(RasterWide, VisibilityEqualsTheScalarLoopBitForBit) {
    const int width = 77, height = 53;
    const raster::Viewport vp{width, height, false};
    // Whole-viewport tile, and a tile that starts off the origin with a ragged right edge.
    const raster::TileRect rects[] = {{0, 0, width, height}, {13, 7, 70, 50}};
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const auto tris = random_triangles(vp, 1500, seed);
        for (const auto& rect : rects)
            for (raster::DepthFunc func : {raster::DepthFunc::Less, raster::DepthFunc::Greater, raster::DepthFunc::Always}) {
                const auto [ref_depth, ref_shaded] = run(tris, rect, width, height, func, nullptr);
                ASSERT_GT(ref_shaded.size(), static_cast<std::size_t>((rect.x1 - rect.x0) * (rect.y1 - rect.y0) / 2));
                for (simd::Isa isa : simd::available_isas()) {
                    SCOPED_TRACE(simd::isa_name(isa) + " seed " + std::to_string(seed) + " func " + std::to_string(static_cast<int>(func)));
                    const auto [depth, shaded] = run(tris, rect, width, height, func, &isa);
                    EXPECT_EQ(std::memcmp(depth.data(), ref_depth.data(), depth.bytes()), 0) << "depth buffers differ";
                    ASSERT_EQ(shaded.size(), ref_shaded.size());
                    for (std::size_t i = 0; i < shaded.size(); ++i)
                        ASSERT_EQ(std::memcmp(&shaded[i], &ref_shaded[i], sizeof(Shaded)), 0)
                            << "fragment " << i << " at (" << ref_shaded[i].x << ", " << ref_shaded[i].y << ")";
                }
            }
    }
}

// The G-buffer background's zeroing (simd/stream.hpp): whole lines by non-temporal stores and
// the partial lines at either end by memset, so exactly the span, at every alignment and
// length around the line size and the 256-byte threshold, and no byte either side.
TEST(StreamZero, ZeroesExactlyTheSpanAtEveryAlignment) {
    alignas(64) static unsigned char buffer[4096];
    for (std::size_t offset = 0; offset < 64; ++offset)
        for (std::size_t n : {0u, 1u, 63u, 64u, 65u, 255u, 256u, 257u, 319u, 320u, 321u, 512u, 1000u, 1536u, 2048u}) {
            std::memset(buffer, 0xAB, sizeof buffer);
            simd::stream_zero(buffer + 64 + offset, n);
            simd::stream_fence();
            for (std::size_t i = 0; i < sizeof buffer; ++i) {
                const bool inside = i >= 64 + offset && i < 64 + offset + n;
                ASSERT_EQ(buffer[i], inside ? 0 : 0xAB) << "offset " << offset << ", n " << n << ", byte " << i;
            }
        }
}

}  // namespace
}  // namespace tessera

