// The extreme-case numerical stability suite (docs/numerics.md has one row per case, with
// the figures these tests print as "FIGURE name: value").
#include <algorithm>
#include <mutex>
#include <numeric>

#include <glm/gtc/matrix_transform.hpp>

#include "../unit/reference_raster.hpp"
#include "core/rng.hpp"
#include "numerics_helpers.hpp"
#include "shaders_cpp/blur.hpp"

namespace tessera::numerics {
namespace {

// 1. A triangle a million times the viewport.
TEST(Extreme, C01_HugeTriangle) {
    Scene s = view_space_scene();
    add_mesh(s, {{-1e6f, -1e6f, -1.0f}, {1e6f, -1e6f, -1.0f}, {0.0f, 1e6f, -1.0f}});
    const FrameResult f = render_frame(s, settings());
    expect_sane(f);
    EXPECT_EQ(covered(f), 96 * 64);
    double worst = 0;
    for (const auto& p : f.buffers.position->texels()) worst = std::max(worst, std::fabs(static_cast<double>(p.z) + 1.0));
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(f.report.triangles.clipped, 1u);
    figure("c01_huge_max_view_z_error_m", num(worst));
}

// 2. Every vertex behind the camera.
TEST(Extreme, C02_AllBehindTheCamera) {
    Scene s = view_space_scene();
    add_mesh(s, {{-1, -1, 1}, {1, -1, 1}, {0, 1, 1}});
    add_mesh(s, {{-1, -1, 2}, {0, 1, 2}, {1, -1, 2}});
    const FrameResult f = render_frame(s, settings());
    expect_sane(f);
    EXPECT_EQ(covered(f), 0);
    EXPECT_EQ(f.report.triangles.binned, 0u);
    figure("c02_behind_covered_pixels", std::to_string(covered(f)));
}

// 3. Crossing w = 0 at a grazing angle: a floor-like triangle from in front of the camera to
// behind it, 2 cm below eye level. Coverage is compared with a ray cast in double.
TEST(Extreme, C03_CrossingWZeroAtAGrazingAngle) {
    Scene s = view_space_scene();
    const glm::vec3 a(-2, -0.02f, -20), b(2, -0.02f, -20), c(0, -0.02f, 5);
    add_mesh(s, {a, b, c});
    RenderSettings r = settings();
    r.cull_back_faces = false;
    const FrameResult f = render_frame(s, r);
    expect_sane(f);
    const glm::dmat4 proj = glm::inverse(glm::dmat4(resolve_camera(s, r).projection));
    int mismatches = 0, inside = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const glm::dvec4 far_pt = proj * glm::dvec4((x + 0.5) / r.width * 2 - 1, 1 - (y + 0.5) / r.height * 2, 1, 1);
            const glm::dvec3 d = glm::dvec3(far_pt) / far_pt.w;
            bool hit = false;
            if (d.y < 0) {
                const double t = -0.02 / d.y;
                const glm::dvec3 p = t * d;
                const glm::dvec3 A(a), B(b), C(c);
                auto side = [](glm::dvec3 u, glm::dvec3 v, glm::dvec3 q) { return (v.x - u.x) * (q.z - u.z) - (v.z - u.z) * (q.x - u.x); };
                const double s0 = side(A, B, p), s1 = side(B, C, p), s2 = side(C, A, p);
                hit = ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) && -p.z >= 0.1;
            }
            inside += hit;
            mismatches += hit != (f.buffers.position->at(x, y).w != 0.0f);
        }
    EXPECT_GT(inside, 200);
    // Only pixels whose centre is within rounding of the silhouette may differ.
    EXPECT_LE(mismatches, 2 * r.width / 10);
    figure("c03_grazing_w0_pixels_differing_from_ray_cast", std::to_string(mismatches) + " of " + std::to_string(inside));
}

// 4. Zero-area triangles: collinear and repeated vertices. Dropped and counted as culled.
TEST(Extreme, C04_ZeroArea) {
    Scene s = view_space_scene();
    add_mesh(s, {{-1, -1, -3}, {0, 0, -3}, {1, 1, -3}, {0.5f, 0.2f, -3}, {0.5f, 0.2f, -3}, {-0.3f, 0.4f, -3},
                 {0.2f, 0.2f, -3}, {0.2f, 0.2f, -3}, {0.2f, 0.2f, -3}});
    const FrameResult f = render_frame(s, settings());
    expect_sane(f);
    EXPECT_EQ(covered(f), 0);
    EXPECT_EQ(f.report.triangles.culled, 3u);
    figure("c04_zero_area_culled", std::to_string(f.report.triangles.culled) + " of 3");
}

// 5. Slivers 1e-6 pixels wide: coverage equals the exact reference (usually nothing).
TEST(Extreme, C05_Slivers) {
    Pcg32 rng(8);
    std::vector<glm::vec4> tris;
    for (int i = 0; i < 500; ++i) {
        const double cx = rng.next_float() * 96, cy = rng.next_float() * 64, ang = rng.next_float() * 6.28, len = 5 + rng.next_float() * 80;
        const double wdt = 1e-6;
        const double px[3] = {cx, cx + len * std::cos(ang), cx + 0.5 * len * std::cos(ang) - wdt * std::sin(ang)};
        const double py[3] = {cy, cy + len * std::sin(ang), cy + 0.5 * len * std::sin(ang) + wdt * std::cos(ang)};
        for (int k = 0; k < 3; ++k)
            tris.emplace_back(static_cast<float>(px[k] / 96 * 2 - 1), static_cast<float>(1 - py[k] / 64 * 2), 0.0f, 1.0f);
    }
    const auto engine = test::engine_coverage(tris, 96, 64, 16, 2);
    std::size_t pixels = 0;
    for (int t = 0; t < 500; ++t) {
        const glm::vec4 v[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
        ASSERT_EQ(engine[static_cast<std::size_t>(t)], test::reference_coverage(test::snap_triangle(v, 96, 64), 96, 64));
        pixels += engine[static_cast<std::size_t>(t)].size();
    }
    figure("c05_sliver_pixels_covered", std::to_string(pixels) + " by 500 slivers, all equal to the exact reference");
}

// 6. 1,000 sub-pixel triangles in one pixel (a fan around a point inside it): the pixel is
// hit exactly once, its neighbours never.
TEST(Extreme, C06_ThousandSubPixelTrianglesInOnePixel) {
    const int w = 16, h = 16, n = 1000;
    std::vector<glm::vec4> clip{{(8.5f - 0.013f) / w * 2 - 1, 1 - (8.5f + 0.021f) / h * 2, 0.5f, 1}};
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * i / n;
        clip.emplace_back(static_cast<float>((8.5 + 0.3 * std::cos(a)) / w * 2 - 1),
                          static_cast<float>(1 - (8.5 + 0.3 * std::sin(a)) / h * 2), 0.5f, 1.0f);
    }
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = 0; i < n; ++i) idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % n});
    ThreadPool pool(2);
    raster::Rasterizer r({w, h}, 8, 0, pool);
    r.set_depth_func(raster::DepthFunc::Always);
    const std::vector<float> none;
    r.draw(0, {clip, none, idx, raster::CullMode::None});
    ImageR32F depth(w, h, 1.0f);
    std::vector<int> hits(w * h, 0);
    r.execute(depth, [&](const raster::Fragment& f) { ++hits[static_cast<std::size_t>(f.y * w + f.x)]; });
    EXPECT_EQ(hits[8 * w + 8], 1);
    EXPECT_EQ(std::accumulate(hits.begin(), hits.end(), 0), 1);
    EXPECT_GT(r.stats().culled, 0u) << "some of them snap to zero area";
    figure("c06_subpixel_fan_hits", std::to_string(hits[8 * w + 8]) + " (pixel), " +
                                        std::to_string(r.stats().culled) + " of 1000 snapped to zero area");
}

}  // namespace
}  // namespace tessera::numerics
