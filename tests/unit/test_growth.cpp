// The growth study (analysis/growth.hpp): its fits, and what it measures.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "analysis/growth.hpp"
#include "core/error.hpp"
#include "scene/scene_source.hpp"

namespace tessera {
namespace {

TEST(Growth, TheLineFitRecoversALineAndScoresNoise) {
    const std::vector<double> x = {1e4, 1e5, 1e6, 1e7};
    std::vector<double> y;
    for (const double v : x) y.push_back(3.0 + 2e-6 * v);
    const analysis::LinearFit f = analysis::fit_line(x, y);
    EXPECT_NEAR(f.intercept, 3.0, 1e-9);
    EXPECT_NEAR(f.slope, 2e-6, 1e-15);
    EXPECT_NEAR(f.r2, 1.0, 1e-12);
    // Off the line: R^2 below 1, and the fit through the middle of the points.
    const analysis::LinearFit noisy = analysis::fit_line({0, 1, 2, 3}, {0, 2, 1, 3});
    EXPECT_LT(noisy.r2, 0.9);
    EXPECT_NEAR(noisy.slope, 0.8, 1e-12);
    EXPECT_NEAR(noisy.intercept, 0.3, 1e-12);
    // Too few points, or no spread in x: no fit rather than a division by zero.
    EXPECT_EQ(analysis::fit_line({1}, {1}).slope, 0.0);
    EXPECT_EQ(analysis::fit_line({2, 2}, {1, 3}).slope, 0.0);
}

TEST(Growth, ThePowerLawExponentIsTheLogLogSlope) {
    std::vector<double> x, linear, quadratic, flat;
    for (double v = 1e3; v <= 1e7; v *= 10) x.push_back(v), linear.push_back(5e-3 * v), quadratic.push_back(1e-9 * v * v), flat.push_back(7.0);
    EXPECT_NEAR(analysis::power_law_exponent(x, linear), 1.0, 1e-9);
    EXPECT_NEAR(analysis::power_law_exponent(x, quadratic), 2.0, 1e-9);
    EXPECT_NEAR(analysis::power_law_exponent(x, flat), 0.0, 1e-9);
}

TEST(Growth, GridScenesHaveTheirTrianglesAndBadGridsAreRefusedByName) {
    for (const int n : {1, 2, 3}) {
        const Scene s = load_scene("spheres_grid:" + std::to_string(n));
        std::size_t triangles = 0;
        for (const MeshInstance& inst : s.instances) triangles += s.meshes[static_cast<std::size_t>(inst.mesh)].indices.size() / 3;
        EXPECT_EQ(triangles, static_cast<std::size_t>(1984 * n * n * n + 32)) << n;
        EXPECT_EQ(s.source, "spheres_grid:" + std::to_string(n));
    }
    for (const char* bad : {"spheres_grid:0", "spheres_grid:65", "spheres_grid:x", "spheres_grid:2x", "spheres_grid:"}) {
        try {
            (void)load_scene(bad);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("[1, 64]"), std::string::npos) << e.what();
        }
    }
}

// Each point's work is what it claims (triangles submitted, pixels rendered), every stage has
// a time, and the frame is their sum.
TEST(Growth, StudiesMeasureTheirWork) {
    analysis::GrowthSettings s;
    s.base.threads = 2;
    s.base.width = 64, s.base.height = 36;
    s.grids = {1, 2};
    s.sizes = {{32, 18}, {64, 36}};
    s.frames = 1, s.warmup = 0;
    ThreadPool pool(2);
    const analysis::GrowthStudy t = analysis::measure_triangle_growth(s, pool);
    ASSERT_EQ(t.points.size(), 2u);
    EXPECT_EQ(t.points[0].work, 1984.0 + 32.0);
    EXPECT_EQ(t.points[1].work, 8 * 1984.0 + 32.0);
    ASSERT_FALSE(t.stages.empty());
    EXPECT_EQ(t.stages.front(), "gbuffer");
    EXPECT_EQ(t.stages.back(), "frame");
    const analysis::GrowthStudy p = analysis::measure_pixel_growth(s, pool);
    ASSERT_EQ(p.points.size(), 2u);
    EXPECT_EQ(p.points[0].work, 32.0 * 18.0);
    EXPECT_EQ(p.points[1].label, "64x36");
    for (const analysis::GrowthStudy* g : {&t, &p})
        for (const analysis::GrowthPoint& point : g->points) {
            ASSERT_EQ(point.median_ms.size(), g->stages.size());
            double sum = 0.0;
            for (std::size_t k = 0; k + 1 < point.median_ms.size(); ++k) {
                EXPECT_GT(point.median_ms[k], 0.0) << g->stages[k];
                sum += point.median_ms[k];
            }
            EXPECT_NEAR(point.median_ms.back(), sum, 1e-9 * sum);
        }
    // The report names every stage and the unit of work.
    const std::string md = analysis::growth_markdown(t);
    EXPECT_NE(md.find("ns per triangle"), std::string::npos);
    EXPECT_NE(md.find("| gbuffer |"), std::string::npos);
    EXPECT_NE(analysis::growth_csv(p).find("64x36,2304,"), std::string::npos);
}

}  // namespace
}  // namespace tessera
