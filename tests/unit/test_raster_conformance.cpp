// Raster conformance: the engine's coverage is bit-identical to the exact reference
// (reference_raster.hpp) for 10,000 seeded random triangles of every kind, on the
// single-thread path and the binned multithreaded path, for tile sizes 8, 16 and 64.
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include <cstdio>
#include <mutex>

#include "reference_raster.hpp"

namespace tessera {
namespace {

constexpr int kW = 77, kH = 53;  // odd sizes: partial tiles on both axes for every tile size

enum Kind { Ordinary, Sliver, SubPixel, Huge, AxisAligned, OnPixelCentres, kKinds };

// NDC coordinate of window position p (pixels) along an axis of `size` pixels.
float ndc_x(double px) { return static_cast<float>(px / kW * 2.0 - 1.0); }
float ndc_y(double py) { return static_cast<float>(1.0 - py / kH * 2.0); }

std::vector<glm::vec4> random_triangles(std::uint64_t seed, int count) {
    Pcg32 rng(seed);
    auto u = [&] { return static_cast<double>(rng.next_float()); };
    std::vector<glm::vec4> out;
    for (int t = 0; t < count; ++t) {
        const Kind kind = static_cast<Kind>(t % kKinds);
        double x[3], y[3];
        const double cx = u() * (kW + 20) - 10, cy = u() * (kH + 20) - 10;
        for (int i = 0; i < 3; ++i) {
            switch (kind) {
                case Ordinary: x[i] = cx + (u() - 0.5) * 40; y[i] = cy + (u() - 0.5) * 40; break;
                case SubPixel: x[i] = cx + (u() - 0.5) * 1.5; y[i] = cy + (u() - 0.5) * 1.5; break;
                case Huge: x[i] = (u() - 0.5) * kW * 200; y[i] = (u() - 0.5) * kH * 200; break;  // inside the guard band
                case OnPixelCentres:  // pixel centres, edges and corners
                    x[i] = std::floor(cx + (u() - 0.5) * 30) + 0.5 * std::floor(u() * 3);
                    y[i] = std::floor(cy + (u() - 0.5) * 30) + 0.5 * std::floor(u() * 3);
                    break;
                default: break;
            }
        }
        if (kind == Sliver) {  // long and thin: 0.001 to 0.5 pixels across
            const double a = u() * 6.2832, len = 10 + u() * 60, wdt = 0.001 + u() * 0.5;
            x[0] = cx; y[0] = cy;
            x[1] = cx + len * std::cos(a); y[1] = cy + len * std::sin(a);
            x[2] = cx + len * 0.5 * std::cos(a) - wdt * std::sin(a); y[2] = cy + len * 0.5 * std::sin(a) + wdt * std::cos(a);
        } else if (kind == AxisAligned) {  // a right triangle with a horizontal and a vertical edge
            const double dx = (u() - 0.5) * 40, dy = (u() - 0.5) * 40;
            const double ox = std::floor(cx) + (u() < 0.5 ? 0.5 : 0.0), oy = std::floor(cy) + (u() < 0.5 ? 0.5 : 0.0);
            x[0] = ox; y[0] = oy; x[1] = ox + dx; y[1] = oy; x[2] = ox; y[2] = oy + dy;
        }
        if (u() < 0.5) { std::swap(x[1], x[2]); std::swap(y[1], y[2]); }  // both windings
        for (int i = 0; i < 3; ++i) out.emplace_back(ndc_x(x[i]), ndc_y(y[i]), 0.0f, 1.0f);
    }
    return out;
}

struct Config {
    unsigned threads;
    int tile;
};

class CoverageConformance : public testing::TestWithParam<Config> {};

TEST_P(CoverageConformance, BitIdenticalToTheExactReference) {
    const int count = 10000;
    const auto tris = random_triangles(2024, count);
    const auto engine = test::engine_coverage(tris, kW, kH, GetParam().tile, GetParam().threads);
    int mismatches = 0;
    for (int t = 0; t < count; ++t) {
        const glm::vec4 v[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
        const auto ref = test::reference_coverage(test::snap_triangle(v, kW, kH), kW, kH);
        if (engine[static_cast<std::size_t>(t)] != ref && ++mismatches <= 5)
            ADD_FAILURE() << "triangle " << t << " (kind " << t % kKinds << "): engine covers "
                          << engine[static_cast<std::size_t>(t)].size() << " pixels, reference " << ref.size();
    }
    EXPECT_EQ(mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(Paths, CoverageConformance,
                         testing::Values(Config{0, 8}, Config{0, 16}, Config{0, 64}, Config{2, 8}, Config{4, 16},
                                         Config{3, 64}),
                         [](const auto& info) {
                             return "threads" + std::to_string(info.param.threads) + "_tile" + std::to_string(info.param.tile);
                         });

TEST(CoverageConformance, BackFaceCullingFollowsTheWinding) {
    const auto tris = random_triangles(99, 600);
    const auto engine = test::engine_coverage(tris, kW, kH, 16, 2, raster::CullMode::Back);
    for (int t = 0; t < 600; ++t) {
        const glm::vec4 v[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
        ASSERT_EQ(engine[static_cast<std::size_t>(t)], test::reference_coverage(test::snap_triangle(v, kW, kH), kW, kH, true))
            << "triangle " << t;
    }
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// Perspective-correct varyings and screen-affine depth against a double-precision reference
// computed from the same snapped vertices. The measured maxima are stated in
// docs/numerics.md; the bounds here are those figures with a 4x margin.
TEST(InterpolationAccuracy, VaryingsAndDepthAgainstADoubleReference) {
    Pcg32 rng(41);
    auto u = [&] { return rng.next_float() * 2.0f - 1.0f; };
    ThreadPool pool(2);
    double worst_varying = 0, worst_depth = 0;
    long fragments = 0;
    for (int t = 0; t < 300; ++t) {
        raster::Rasterizer r({kW, kH}, 16, 2, pool);
        r.set_depth_func(raster::DepthFunc::Always);
        std::vector<glm::vec4> clip;
        std::vector<float> vary;
        for (int i = 0; i < 3; ++i) {
            const float w = 0.1f + 10.0f * rng.next_float();  // depth ratios up to 100:1
            clip.emplace_back(u() * 1.2f * w, u() * 1.2f * w, u() * 0.99f * w, w);
            vary.push_back(u());
            vary.push_back(u() * 100.0f);
        }
        const std::vector<std::uint32_t> indices{0, 1, 2};  // (read again by execute: DrawInput)
        r.draw(0, {clip, vary, indices, raster::CullMode::None});
        const test::Snapped s = test::snap_triangle(clip.data(), kW, kH);
        const double area = static_cast<double>((s.x[1] - s.x[0]) * (s.y[2] - s.y[0]) - (s.y[1] - s.y[0]) * (s.x[2] - s.x[0]));
        if (area == 0) continue;
        ImageR32F depth(kW, kH, 1.0f);
        std::mutex m;
        r.execute(depth, [&](const raster::Fragment& f) {
            const std::int64_t px = 256 * f.x + 128, py = 256 * f.y + 128;
            double lambda[3];
            for (int i = 0; i < 3; ++i) {
                const int a = (i + 1) % 3, b = (i + 2) % 3;
                lambda[i] = static_cast<double>((s.x[b] - s.x[a]) * (py - s.y[a]) - (s.y[b] - s.y[a]) * (px - s.x[a])) / area;
            }
            double wsum = 0, v0 = 0, v1 = 0, z = 0;
            for (int i = 0; i < 3; ++i) {
                const double inv_w = 1.0 / clip[static_cast<std::size_t>(i)].w;
                wsum += lambda[i] * inv_w;
                v0 += lambda[i] * inv_w * vary[2 * i];
                v1 += lambda[i] * inv_w * vary[2 * i + 1];
                z += lambda[i] * (static_cast<double>(clip[static_cast<std::size_t>(i)].z) * inv_w * 0.5 + 0.5);
            }
            std::lock_guard lock(m);
            worst_varying = std::max({worst_varying, std::fabs(f.varyings[0] - v0 / wsum),
                                      std::fabs(f.varyings[1] - v1 / wsum) / 100.0});
            worst_depth = std::max(worst_depth, std::fabs(f.depth - z));
            ++fragments;
        });
    }
    ASSERT_GT(fragments, 10000);
    RecordProperty("max_varying_error", std::to_string(worst_varying));
    RecordProperty("max_depth_error", std::to_string(worst_depth));
    std::printf("interpolation over %ld fragments: max varying error %.3g (relative to range), max depth error %.3g\n",
                fragments, worst_varying, worst_depth);
    EXPECT_LT(worst_varying, 4 * 2.4e-7);
    EXPECT_LT(worst_depth, 4 * 6e-8);
}

}  // namespace
}  // namespace tessera
