// The error metrics and the chart's Pareto front, on image pairs whose answers are known.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "analysis/chart.hpp"
#include "analysis/metrics.hpp"
#include "analysis/sweep.hpp"

namespace tessera {
namespace {

using analysis::Mask;

ImageR32F constant(int w, int h, float v) { return ImageR32F(w, h, v); }

TEST(Metrics, IdenticalImagesHaveNoError) {
    ImageR32F a(16, 12);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x) a.at(x, y) = static_cast<float>((x * 7 + y * 3) % 11) / 10.0f;
    const auto m = analysis::compare(a, a, Mask(16, 12, 1));
    EXPECT_EQ(m.pixels, 16u * 12u);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.mae, 0.0);
    EXPECT_EQ(m.over_threshold, 0.0);
    EXPECT_NEAR(m.ssim, 1.0, 1e-9);
    EXPECT_EQ(m.psnr, std::numeric_limits<double>::infinity());
}

TEST(Metrics, AConstantOffsetGivesItsSizeAndSign) {
    const auto m = analysis::compare(constant(20, 20, 0.7f), constant(20, 20, 0.5f), Mask(20, 20, 1));
    EXPECT_NEAR(m.rmse, 0.2, 1e-6);
    EXPECT_NEAR(m.mae, 0.2, 1e-6);
    EXPECT_NEAR(m.bias, 0.2, 1e-6);
    EXPECT_NEAR(m.psnr, 10.0 * std::log10(1.0 / 0.04), 1e-4);
    EXPECT_EQ(m.over_threshold, 1.0);
    // SSIM of two constants: only the luminance term, (2 a b + C1) / (a^2 + b^2 + C1).
    const double c1 = 1e-4;
    EXPECT_NEAR(m.ssim, (2 * 0.35 + c1) / (0.49 + 0.25 + c1), 1e-5);
    const auto low = analysis::compare(constant(20, 20, 0.5f), constant(20, 20, 0.7f), Mask(20, 20, 1));
    EXPECT_NEAR(low.bias, -0.2, 1e-6);
}

TEST(Metrics, OnlyMaskedPixelsCount) {
    ImageR32F a = constant(10, 10, 0.5f), b = constant(10, 10, 0.5f);
    Mask mask(10, 10, 0);
    for (int x = 0; x < 10; ++x) {
        a.at(x, 0) = 1.0f;  // wrong, but outside the mask
        mask.at(x, 5) = 1;
    }
    a.at(3, 5) = 0.9f;  // one wrong masked pixel in ten
    const auto m = analysis::compare(a, b, mask);
    EXPECT_EQ(m.pixels, 10u);
    EXPECT_NEAR(m.rmse, std::sqrt(0.16 / 10.0), 1e-6);
    EXPECT_NEAR(m.over_threshold, 0.1, 1e-12);
}

TEST(Metrics, SsimPunishesLostStructureMoreThanAShift) {
    ImageR32F stripes(32, 32), flat = constant(32, 32, 0.5f), shifted(32, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            stripes.at(x, y) = (x / 2) % 2 ? 0.8f : 0.2f;
            shifted.at(x, y) = stripes.at(x, y) + 0.05f;
        }
    const Mask all(32, 32, 1);
    const auto blurred = analysis::compare(flat, stripes, all), offset = analysis::compare(shifted, stripes, all);
    EXPECT_LT(blurred.ssim, 0.1);   // same mean, no structure
    EXPECT_GT(offset.ssim, 0.95);   // same structure, slightly brighter
    EXPECT_GT(blurred.rmse, offset.rmse);
}

TEST(Metrics, RgbErrorsAverageTheChannels) {
    ImageRGB32F a(8, 8, glm::vec3(0.5f)), b(8, 8, glm::vec3(0.5f, 0.5f, 0.8f));
    const auto m = analysis::compare(a, b, Mask(8, 8, 1));
    EXPECT_NEAR(m.rmse, std::sqrt(0.09 / 3.0), 1e-6);
    EXPECT_NEAR(m.bias, -0.1, 1e-6);
    EXPECT_EQ(m.over_threshold, 1.0);  // the blue channel is 0.3 off everywhere
}

TEST(Metrics, DepthEdgesAreSilhouettesAndDepthSteps) {
    ImageRGBA32F p(10, 6, glm::vec4(0.0f));
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 8; ++x) p.at(x, y) = glm::vec4(0.0f, 0.0f, x < 4 ? -1.0f : -2.0f, 1.0f);
    const Mask edges = analysis::depth_edge_mask(p);
    const Mask covered = analysis::coverage_mask(p);
    for (int y = 0; y < 6; ++y) {
        EXPECT_EQ(edges.at(3, y), 1) << "the near side of the depth step";
        EXPECT_EQ(edges.at(4, y), 1) << "the far side of the depth step";
        EXPECT_EQ(edges.at(7, y), 1) << "next to the background";
        EXPECT_EQ(edges.at(1, y), 0);
        EXPECT_EQ(edges.at(9, y), 0) << "background is never an edge";
        EXPECT_EQ(covered.at(9, y), 0);
        EXPECT_EQ(covered.at(0, y), 1);
    }
}

TEST(Chart, ParetoFrontKeepsOnlyUnbeatenPoints) {
    const std::vector<analysis::ChartPoint> pts = {{1, 0.5, ""}, {2, 0.3, ""}, {3, 0.4, ""}, {4, 0.1, ""}, {2.5, 0.3, ""}};
    const auto front = analysis::pareto_front(pts);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(front[0], 0u);
    EXPECT_EQ(front[1], 1u);
    EXPECT_EQ(front[2], 3u);
}

analysis::SweepRow row(AoMethod method, int samples, double ms, double rmse) {
    analysis::SweepRow r;
    r.config.method = method, r.config.samples = samples;
    r.time.median_ms = ms, r.all.rmse = rmse;
    return r;
}

TEST(Sweep, AFrontIsBelowOnlyWhereEveryBudgetHasABetterPoint) {
    using analysis::compare_fronts;
    const AoMethod K = AoMethod::Kernel, R = AoMethod::RayMarch;
    // The ray march better at every kernel point's time, and first: below everywhere.
    std::vector<analysis::SweepRow> rows = {row(K, 4, 2.0, 0.20), row(K, 16, 5.0, 0.15), row(R, 4, 1.5, 0.12), row(R, 16, 4.0, 0.05)};
    EXPECT_TRUE(compare_fronts(rows, R, K).below_everywhere);
    EXPECT_FALSE(compare_fronts(rows, K, R).below_everywhere);
    // A faster kernel point than any ray march: fails at that budget, with no ray march yet.
    rows.push_back(row(K, 1, 1.0, 0.30));
    analysis::FrontComparison c = compare_fronts(rows, R, K);
    EXPECT_FALSE(c.below_everywhere);
    EXPECT_EQ(c.budget_ms, 1.0);
    EXPECT_TRUE(c.best.empty());
    EXPECT_EQ(c.other_best_rmse, 0.30);
    // A ray march point as fast with as much error is not below: equal is not better.
    rows.push_back(row(R, 1, 1.0, 0.30));
    c = compare_fronts(rows, R, K);
    EXPECT_FALSE(c.below_everywhere);
    EXPECT_EQ(c.best_rmse, 0.30);
    rows.back().all.rmse = 0.29;
    EXPECT_TRUE(compare_fronts(rows, R, K).below_everywhere);
    // A kernel point that beats the ray march's best at its own time, later on.
    rows.push_back(row(K, 64, 4.5, 0.04));
    c = compare_fronts(rows, R, K);
    EXPECT_FALSE(c.below_everywhere);
    EXPECT_EQ(c.budget_ms, 4.5);
    EXPECT_EQ(c.best_rmse, 0.05);
    EXPECT_EQ(c.other_best_rmse, 0.04);
}

TEST(Chart, SvgHasEverySeriesAndPoint) {
    analysis::Chart c;
    c.title = "t <&>";
    c.series.push_back({"a", {{1, 0.1, "4"}, {10, 0.01, "16"}}, true, false});
    c.series.push_back({"b", {{3, 0.05, ""}}, false, false});
    const std::string svg = analysis::chart_svg(c);
    EXPECT_NE(svg.find("t &lt;&amp;&gt;"), std::string::npos);
    std::size_t circles = 0;
    for (std::size_t p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) ++circles;
    EXPECT_EQ(circles, 3u + 2u);  // three points and two legend markers
}

}  // namespace
}  // namespace tessera
