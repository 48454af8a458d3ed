// The rasterizer: coverage against a brute-force reference with the same snapping and
// top-left rule, watertight shared edges, culling, perspective-correct interpolation.
#include <array>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "raster/rasterizer.hpp"
#include "reference_raster.hpp"

namespace tessera {
namespace {

using raster::CullMode;

struct Capture {
    std::map<std::pair<int, int>, int> hits;
    std::map<std::pair<int, int>, float> varying0;
};

// Draws triangles given in clip space (one draw call each, each nearer than the last so the
// depth test never hides a second hit) and counts the fragments per pixel.
Capture draw(const std::vector<glm::vec4>& clip, const std::vector<std::uint32_t>& idx, int w, int h, int tile,
             unsigned threads, CullMode cull = CullMode::None, const std::vector<float>& varyings = {}) {
    ThreadPool pool(threads);
    const int nv = varyings.empty() ? 0 : 1;
    raster::Rasterizer r({w, h}, tile, nv, pool);
    std::vector<glm::vec4> c = clip;
    // (Each draw's indices and varyings are read again by execute: DrawInput.)
    std::vector<std::vector<std::uint32_t>> ones(idx.size() / 3);
    for (std::size_t t = 0; t < idx.size() / 3; ++t) {
        std::vector<std::uint32_t>& one = ones[t];
        one.assign(idx.begin() + static_cast<std::ptrdiff_t>(3 * t), idx.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
        std::vector<glm::vec4> pos = c;
        for (auto i : one) pos[i].z = (0.9f - 1e-4f * static_cast<float>(t)) * pos[i].w;
        r.draw(static_cast<std::uint32_t>(t), {pos, varyings, one, cull});
    }
    ImageR32F depth(w, h, 1.0f);
    Capture cap;
    std::mutex mutex;  // tiles run concurrently; the map is shared
    r.execute(depth, [&](const raster::Fragment& f) {
        std::lock_guard lock(mutex);
        ++cap.hits[{f.x, f.y}];
        if (nv) cap.varying0[{f.x, f.y}] = f.varyings[0];
    });
    return cap;
}

// The exact reference rasterizer (reference_raster.hpp), as a pixel -> count map.
std::map<std::pair<int, int>, int> reference(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int w, int h) {
    const glm::vec4 v[3] = {a, b, c};
    std::map<std::pair<int, int>, int> out;
    for (std::uint32_t p : test::reference_coverage(test::snap_triangle(v, w, h), w, h)) out[{static_cast<int>(p) % w, static_cast<int>(p) / w}] = 1;
    return out;
}

// (Random-triangle coverage against the reference: test_raster_conformance.cpp.)

TEST(Rasterizer, SharedEdgesAreWatertightInAPerspectiveGrid) {
    // A 7x5 grid of quads in a tilted plane, seen in perspective, partly off screen.
    const int w = 97, h = 73, n = 7, m = 5;
    const glm::mat4 vp = glm::perspective(1.0f, static_cast<float>(w) / h, 0.1f, 100.0f) *
                         glm::lookAt(glm::vec3(0.3f, 1.7f, 2.2f), glm::vec3(0.1f, 0, 0), glm::vec3(0, 1, 0));
    std::vector<glm::vec4> clip;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -1.1f + 2.3f * i / n + 0.03f * ((i * 7 + j * 3) % 5);
            const float z = -1.0f + 2.1f * j / m + 0.02f * ((i * 3 + j * 5) % 4);
            clip.push_back(vp * glm::vec4(x, 0, z, 1));
        }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    const auto cap = draw(clip, idx, w, h, 16, 2);
    int covered = 0;
    for (const auto& [px, count] : cap.hits) {
        EXPECT_EQ(count, 1) << "pixel (" << px.first << ", " << px.second << ") hit " << count << " times";
        ++covered;
    }
    // The union's coverage: the same grid as 2 big triangles per row would differ, so compare
    // against the sum of per-triangle references instead.
    std::map<std::pair<int, int>, int> ref;
    for (std::size_t t = 0; t < idx.size(); t += 3)
        for (const auto& [px, c] : reference(clip[idx[t]], clip[idx[t + 1]], clip[idx[t + 2]], w, h)) ref[px] += c;
    EXPECT_EQ(cap.hits, ref);
    EXPECT_GT(covered, w * h / 4);
}

TEST(Rasterizer, BackFacesAreCulledAndZeroAreaIsDropped) {
    const std::vector<glm::vec4> ccw{{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
    EXPECT_FALSE(draw(ccw, {0, 1, 2}, 32, 32, 16, 0, CullMode::Back).hits.empty());
    EXPECT_TRUE(draw(ccw, {0, 2, 1}, 32, 32, 16, 0, CullMode::Back).hits.empty());
    EXPECT_FALSE(draw(ccw, {0, 2, 1}, 32, 32, 16, 0, CullMode::None).hits.empty());
    const std::vector<glm::vec4> line{{-0.5f, -0.5f, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.5f, 0, 1}};
    EXPECT_TRUE(draw(line, {0, 1, 2}, 32, 32, 16, 0).hits.empty());
}

TEST(Rasterizer, VaryingsArePerspectiveCorrect) {
    // A plane tilted away from the camera; the varying is view-space x. At every fragment it
    // must equal x where the ray through the pixel centre meets the plane.
    const int w = 64, h = 48;
    const float aspect = static_cast<float>(w) / h, fov = 1.2f;
    const glm::mat4 proj = glm::perspective(fov, aspect, 0.1f, 50.0f);
    const std::vector<glm::vec3> view{{-2, -1, -1.5f}, {2, -1, -6}, {0, 2, -3}};
    std::vector<glm::vec4> clip;
    std::vector<float> vary;
    for (const auto& p : view) {
        clip.push_back(proj * glm::vec4(p, 1));
        vary.push_back(p.x);
    }
    const glm::vec3 n = glm::normalize(glm::cross(view[1] - view[0], view[2] - view[0]));
    const auto cap = draw(clip, {0, 1, 2}, w, h, 16, 1, CullMode::None, vary);
    ASSERT_GT(cap.varying0.size(), 100u);
    const float t = std::tan(fov / 2);
    double max_rel = 0;
    for (const auto& [px, value] : cap.varying0) {
        const float ndc_x = (px.first + 0.5f) / w * 2 - 1, ndc_y = 1 - (px.second + 0.5f) / h * 2;
        const glm::vec3 dir(ndc_x * t * aspect, ndc_y * t, -1.0f);
        const float s = glm::dot(n, view[0]) / glm::dot(n, dir);
        max_rel = std::max(max_rel, static_cast<double>(std::fabs(value - s * dir.x)));
    }
    // Snapping vertices to 1/256 pixel moves the plane slightly: 1e-3 scene units here.
    EXPECT_LT(max_rel, 1e-3);
}

// draw_all (every draw's chunks in one parallel loop) sets up the same triangles, in the same
// order, as one draw() after another: the same depth buffer and the same fragments, with draws
// of many chunks, of one triangle, of none, overlapping at equal depth (so the order decides);
// and so for any order its threads take the draws in (`order`), which must name each once.
TEST(Rasterizer, DrawAllIsTheSameAsOneDrawAfterAnother) {
    const int w = 131, h = 77;
    Pcg32 rng(11);
    std::vector<std::vector<glm::vec4>> clip(6);
    std::vector<std::vector<float>> vary(6);
    std::vector<std::vector<std::uint32_t>> idx(6);
    const std::size_t sizes[6] = {9000, 1, 0, 4100, 2048, 37};
    for (std::size_t d = 0; d < 6; ++d) {
        for (std::size_t t = 0; t < sizes[d]; ++t)
            for (int k = 0; k < 3; ++k) {
                const float wc = 0.5f + rng.next_float();
                clip[d].push_back({(rng.next_float() * 2.4f - 1.2f) * wc, (rng.next_float() * 2.4f - 1.2f) * wc,
                                   (d % 2 ? 0.5f : -0.2f + 0.1f * rng.next_float()) * wc, wc});
                vary[d].push_back(static_cast<float>(d) + rng.next_float());
                idx[d].push_back(static_cast<std::uint32_t>(idx[d].size()));
            }
    }
    struct Hit {
        std::uint32_t draw, primitive;
        float depth, v;
    };
    auto render = [&](bool all, unsigned threads, const std::vector<std::uint32_t>& order = {}) {
        ThreadPool pool(threads);
        raster::Rasterizer r({w, h}, 32, 1, pool);
        std::vector<raster::DrawCall> calls;
        for (std::size_t d = 0; d < 6; ++d) {
            const raster::DrawInput in{clip[d], vary[d], idx[d], d == 3 ? CullMode::Back : CullMode::None};
            if (all) calls.push_back({static_cast<std::uint32_t>(d), in});
            else r.draw(static_cast<std::uint32_t>(d), in);
        }
        if (all) r.draw_all(calls, order);
        ImageR32F depth(w, h, 1.0f);
        std::vector<Hit> last(static_cast<std::size_t>(w * h), Hit{~0u, ~0u, 0.0f, 0.0f});
        r.execute(depth, [&](const raster::Fragment& f) {  // each pixel belongs to one tile
            last[static_cast<std::size_t>(f.y * w + f.x)] = {f.draw, f.primitive, f.depth, f.varyings[0]};
        });
        return std::make_pair(depth, last);
    };
    const auto [depth_one, hits_one] = render(false, 2);
    const std::vector<std::vector<std::uint32_t>> orders = {{}, {5, 4, 3, 2, 1, 0}, {3, 0, 5, 1, 4, 2}};
    for (const unsigned threads : {0u, 1u, 2u, 4u})
        for (const std::vector<std::uint32_t>& order : orders) {
            const auto [depth_all, hits_all] = render(true, threads, order);
            ASSERT_EQ(std::memcmp(depth_one.data(), depth_all.data(), depth_one.bytes()), 0) << threads << " threads, order " << order.size();
            ASSERT_EQ(std::memcmp(hits_one.data(), hits_all.data(), hits_one.size() * sizeof(Hit)), 0) << threads << " threads";
        }
    for (const std::vector<std::uint32_t>& bad : {std::vector<std::uint32_t>{0, 1, 2}, {0, 1, 2, 3, 4, 4}, {0, 1, 2, 3, 4, 6}})
        EXPECT_THROW(render(true, 2, bad), std::invalid_argument);
}

// Items whose clipping fans outgrow the room their slab had left move to a new slab whole: every
// triangle set up once, in submission order, with its own clipped corners. Each triangle here
// crosses the near and the far plane (a pentagon: three fan triangles), 5000 of them in three
// work items, so that on one worker the second item outgrows its slab.
TEST(SetupBlocks, ClippedItemsMoveToANewSlabWhole) {
    const std::size_t n = 5000;
    std::vector<glm::vec4> clip;
    std::vector<float> vary;
    std::vector<std::uint32_t> idx;
    Pcg32 rng(19);
    for (std::size_t t = 0; t < n; ++t) {
        const float x = rng.next_float() * 1.6f - 0.9f, y = rng.next_float() * 1.6f - 0.9f;
        clip.insert(clip.end(), {{x, y, 0.5f, 1.0f}, {x + 0.2f, y, 1.5f, 1.0f}, {x, y + 0.2f, -1.5f, 1.0f}});
        for (int k = 0; k < 3; ++k) {
            vary.push_back(static_cast<float>(t));  // each corner's varying names its triangle
            idx.push_back(static_cast<std::uint32_t>(idx.size()));
        }
    }
    for (const unsigned threads : {0u, 1u, 2u}) {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        ThreadPool pool(threads);
        raster::Rasterizer r({97, 61}, 32, 1, pool);
        r.draw(4, {clip, vary, idx, CullMode::None});
        ASSERT_EQ(r.stats().clipped, n);
        const raster::SetupList& list = r.triangles();
        ASSERT_EQ(list.size(), 3 * n);
        std::vector<int> seen(n, 0);
        std::uint32_t last = 0;
        float scratch[3];
        for (std::size_t b = 0; b < list.blocks(); ++b)
            for (std::size_t k = 0; k < list.block(b).triangles.size(); ++k) {
                const std::uint32_t ref = raster::SetupList::reference(b, k);
                const raster::SetupTriangle& t = list.triangle(ref);
                ASSERT_EQ(t.draw, 4u);
                ASSERT_LT(t.primitive, n);
                ASSERT_GE(t.primitive, last) << "submission order";
                last = t.primitive;
                ++seen[t.primitive];
                ASSERT_TRUE(t.corners & raster::kClippedCorners);
                const float* c = list.corners(ref, t, scratch);
                for (int corner = 0; corner < 3; ++corner) ASSERT_EQ(c[corner], static_cast<float>(t.primitive)) << "block " << b << ", " << k;
            }
        for (std::size_t t = 0; t < n; ++t) ASSERT_EQ(seen[t], 3) << "triangle " << t;
    }
}

// A set-up block's storage keeps its values through growth and moves.
TEST(SetupBlocks, TrivialArrayKeepsItsValues) {
    TrivialArray<std::uint32_t> a;
    a.reserve(2048);
    ASSERT_EQ(a.capacity(), 2048u);
    for (std::uint32_t i = 0; i < 700; ++i) a.push_back(i * 7u);
    std::uint32_t* tail = a.extend(3);
    tail[0] = 1, tail[1] = 2, tail[2] = 3;
    TrivialArray<std::uint32_t> b = std::move(a);
    EXPECT_EQ(a.size(), 0u);
    EXPECT_EQ(a.data(), nullptr);
    ASSERT_EQ(b.size(), 703u);
    for (std::uint32_t i = 0; i < 700; ++i) ASSERT_EQ(b[i], i * 7u);
    EXPECT_EQ(b[702], 3u);
    b.reserve(5000);  // grows, keeping the values
    EXPECT_EQ(b.capacity(), 5000u);
    EXPECT_EQ(b[699], 699u * 7u);
    TrivialArray<std::uint32_t> c;
    c.assign(b.begin() + 100, b.begin() + 110);  // exactly its size
    EXPECT_EQ(c.capacity(), 10u);
    EXPECT_EQ(c[0], 700u);
    b.clear();
    EXPECT_TRUE(b.empty());
}

// A list's references name its triangles: block << kIndexBits | index, in submission order.
TEST(SetupBlocks, ReferencesNameTheTrianglesInOrder) {
    std::vector<raster::SetupTriangle> tris(2500);
    for (std::uint32_t i = 0; i < tris.size(); ++i) tris[i].primitive = i;
    const raster::SetupList list = raster::SetupList::of(tris, 1000);
    ASSERT_EQ(list.blocks(), 3u);
    EXPECT_EQ(list.size(), 2500u);
    EXPECT_EQ(list.block(2).triangles.size(), 500u);
    std::uint32_t last = 0;
    for (std::uint32_t i = 0; i < tris.size(); ++i) {
        const std::uint32_t ref = raster::SetupList::reference(i / 1000, i % 1000);
        EXPECT_EQ(list.triangle(ref).primitive, i);
        if (i) {
            EXPECT_GT(ref, last) << "references order as submission";
        }
        last = ref;
    }
    raster::SetupList empty;
    empty.append({});  // an empty block is not kept
    EXPECT_EQ(empty.blocks(), 0u);
}

// The binner's multiply-for-divide, and its shift for an edge that is a power of two, are the
// integer quotient, for every tile edge the settings allow and every pixel of the largest viewport.
TEST(Binning, TileDividerIsTheQuotient) {
    for (int tile = raster::kMinTileEdge; tile <= raster::kMaxTileWidth; ++tile) {
        const raster::TileDivider div(tile);
        for (int p = 0; p < raster::kMaxViewport; ++p)
            if (div(p) != p / tile) FAIL() << p << " / " << tile << ": " << div(p);
        if ((tile & (tile - 1)) != 0) continue;
        const raster::TileShift shift(tile);
        for (int p = 0; p < raster::kMaxViewport; ++p)
            if (shift(p) != p / tile) FAIL() << p << " >> log2 " << tile << ": " << shift(p);
    }
}

// Binning in parallel ranges gives the lists of the serial loop, whatever the ranges and
// threads: every tile's triangles in submission order, each triangle in every tile its box
// touches, and exactly as many references as the count said.
// Tiles whose edges are not powers of two (divided by TileDivider) and tiles whose edges are
// (by TileShift), neither square: columns and rows divide apart.
class BinningGrids : public ::testing::TestWithParam<raster::TileSize> {};
INSTANTIATE_TEST_SUITE_P(Tiles, BinningGrids, ::testing::Values(raster::TileSize{48, 20}, raster::TileSize{64, 16}));

// The lists as the definition says: triangle by triangle, appended to each tile it touches.
std::vector<std::vector<std::uint32_t>> definition_lists(const std::vector<raster::SetupTriangle>& tris, const raster::TileGrid& grid,
                                                         std::size_t block) {
    std::vector<std::vector<std::uint32_t>> expected(static_cast<std::size_t>(grid.count()));
    for (std::uint32_t i = 0; i < tris.size(); ++i)
        for (int ty = tris[i].min_y / grid.tile.height; ty <= tris[i].max_y / grid.tile.height; ++ty)
            for (int tx = tris[i].min_x / grid.tile.width; tx <= tris[i].max_x / grid.tile.width; ++tx)
                expected[static_cast<std::size_t>(ty * grid.cols() + tx)].push_back(raster::SetupList::reference(i / block, i % block));
    return expected;
}

// count_bins and fill_bins give those lists for every thread count and number of ranges, and
// whichever threads made the blocks (the order the pool's threads take the ranges in).
void expect_definition_lists(const std::vector<raster::SetupTriangle>& tris, const raster::TileGrid& grid, std::size_t block) {
    const std::vector<std::vector<std::uint32_t>> expected = definition_lists(tris, grid, block);
    for (const unsigned makers : {1u, 3u}) {
        const raster::SetupList list = raster::SetupList::of(tris, block, makers);
        ASSERT_EQ(list.blocks(), (tris.size() + block - 1) / block);
        for (const unsigned threads : {0u, 1u, 2u, 5u})
            for (const std::size_t ranges : {std::size_t{1}, std::size_t{3}, std::size_t{16}, std::size_t{40}, raster::bin_ranges(list, threads)}) {
                SCOPED_TRACE(std::to_string(threads) + " threads, " + std::to_string(ranges) + " ranges, " + std::to_string(makers) + " makers");
                ThreadPool pool(threads);
                raster::BinCount count = raster::count_bins(list, grid, ranges, &pool);
                const std::uint64_t references = count.references;
                const raster::Bins bins = raster::fill_bins(list, grid, std::move(count), &pool);
                ASSERT_EQ(bins.references, references);
                ASSERT_EQ(bins.refs.size(), references);
                for (std::size_t t = 0; t < expected.size(); ++t) {
                    const auto got = bins.tile(t);
                    ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), expected[t]) << "tile " << t;
                }
            }
    }
}

TEST_P(BinningGrids, RangesAndThreadsGiveTheSerialLists) {
    const raster::Viewport vp{333, 201};
    const raster::TileGrid grid{vp.width, vp.height, GetParam()};
    Pcg32 rng(3);
    std::vector<raster::SetupTriangle> tris;
    while (tris.size() < 20000) {
        const float size = tris.size() % 97 == 0 ? 3.0f : 0.1f;  // a few cover many tiles
        const glm::vec2 c(rng.next_float() * 2.4f - 1.2f, rng.next_float() * 2.4f - 1.2f);
        auto v = [&] { return glm::vec4(c.x + (rng.next_float() - 0.5f) * size, c.y + (rng.next_float() - 0.5f) * size, 0.5f, 1.0f); };
        raster::SetupTriangle t;
        int order[3];
        if (raster::setup_triangle(v(), v(), v(), vp, CullMode::None, raster::FrontFace::CounterClockwise, t, order) == raster::SetupResult::Ok)
            tris.push_back(t);
    }
    expect_definition_lists(tris, grid, 700);  // blocks of uneven sizes, as the front end's are
}

// A mesh's triangles in its own order, as binning sees a fine mesh: runs of them in one tile
// (which the binner appends by its last tile's window, without dividing), broken where the
// mesh crosses a tile's edge, at every offset in the tile (cells of several sizes, jittered),
// with now and then a triangle that spans tiles or lands elsewhere.
TEST_P(BinningGrids, MeshOrderGivesTheDefinitionsLists) {
    const raster::Viewport vp{333, 201};
    const raster::TileGrid grid{vp.width, vp.height, GetParam()};
    Pcg32 rng(11);
    std::vector<raster::SetupTriangle> tris;
    std::size_t same_tile = 0;
    const auto one_tile = [&](const raster::SetupTriangle& t) {  // its tile, where it has one; else -1
        const int x = t.min_x / grid.tile.width, y = t.min_y / grid.tile.height;
        return x == t.max_x / grid.tile.width && y == t.max_y / grid.tile.height ? y * grid.cols() + x : -1;
    };
    for (const float cell : {1.3f, 3.0f, 7.5f}) {  // pixels
        const auto ndc = [&](float px, float py) {
            return glm::vec4(2.0f * px / static_cast<float>(vp.width) - 1.0f, 1.0f - 2.0f * py / static_cast<float>(vp.height), 0.5f, 1.0f);
        };
        for (float y = 0.0f; y + cell < static_cast<float>(vp.height); y += cell)
            for (float x = 0.0f; x + cell < static_cast<float>(vp.width); x += cell) {
                const float j = (rng.next_float() - 0.5f) * 0.4f * cell;
                glm::vec4 quad[4] = {ndc(x + j, y), ndc(x, y + cell), ndc(x + cell, y + j), ndc(x + cell + j, y + cell)};
                if (rng.next_u32() % 211 == 0) quad[3] = ndc(rng.next_float() * static_cast<float>(vp.width), rng.next_float() * static_cast<float>(vp.height));
                for (const auto& [a, b, c] : {std::array{0, 1, 2}, std::array{2, 1, 3}}) {
                    raster::SetupTriangle t;
                    int order[3];
                    if (raster::setup_triangle(quad[a], quad[b], quad[c], vp, CullMode::None, raster::FrontFace::CounterClockwise, t, order) !=
                        raster::SetupResult::Ok)
                        continue;
                    if (!tris.empty() && one_tile(t) >= 0 && one_tile(t) == one_tile(tris.back())) ++same_tile;
                    tris.push_back(t);
                }
            }
    }
    ASSERT_GT(same_tile, tris.size() / 2) << "most triangles follow one in their own tile";
    expect_definition_lists(tris, grid, 1000);
}

}  // namespace
}  // namespace tessera
