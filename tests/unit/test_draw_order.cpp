// The order the front end's threads take a frame's draws in (pipeline/passes/draw_order.hpp):
// by the band of rows their vertices land in, top first, those that land nowhere last, each
// band in submission order; and submission order for draws too small for it to pay.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/ext/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "pipeline/passes/draw_order.hpp"
#include "raster/rasterizer.hpp"

namespace tessera {
namespace {

// A scene of one mesh, `triangles` triangles over three vertices around the origin, drawn once
// per entry of `heights` at that height in clip space (identity projection: clip = position).
struct Draws {
    Scene scene;
    std::vector<shaders::GBufferUniforms> uniforms;
};
Draws draws_at(const std::vector<float>& heights, std::size_t triangles) {
    Draws d;
    Mesh m;
    m.positions = {{-0.05f, -0.05f, 0.0f}, {0.05f, -0.05f, 0.0f}, {0.0f, 0.05f, 0.0f}};
    for (std::size_t t = 0; t < triangles; ++t) m.indices.insert(m.indices.end(), {0u, 1u, 2u});
    d.scene.meshes.push_back(m);
    for (const float y : heights) {
        d.scene.instances.push_back({0, glm::dmat4(1.0), "draw"});
        shaders::GBufferUniforms u;
        u.model_view = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, y, 0.5f));
        d.uniforms.push_back(u);
    }
    return d;
}

TEST(DrawOrder, LargeDrawsGoByBandTopFirstAndEachBandInSubmissionOrder) {
    const std::size_t large = raster::Rasterizer::kItemTriangles;
    // Window rows from the top: y = 0.9 is 5 % down, 0.5 is 25 %, -0.5 is 75 %.
    Draws d = draws_at({-0.5f, 0.5f, 0.9f, -0.5f, 0.5f, 0.0f}, large);
    // Draw 6: behind the eye (w < 0); draw 7: not finite. Both land nowhere and go last.
    d.scene.instances.push_back({0, glm::dmat4(1.0), "behind"});
    d.uniforms.push_back({});
    d.uniforms.back().projection[3][3] = -1.0f;
    d.scene.instances.push_back({0, glm::dmat4(1.0), "nan"});
    d.uniforms.push_back({});
    d.uniforms.back().model_view[3][1] = std::numeric_limits<float>::quiet_NaN();
    const std::vector<std::uint32_t> order = screen_order(d.scene, d.uniforms, 10);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{2, 1, 4, 5, 0, 3, 6, 7}));
    // One band: submission order.
    EXPECT_EQ(screen_order(d.scene, d.uniforms, 1), (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(DrawOrder, SmallDrawsKeepSubmissionOrder) {
    // Below half an item on average, an item packs several draws: their order is left alone.
    const std::size_t small = raster::Rasterizer::kItemTriangles / 2 - 1;
    const Draws d = draws_at({-0.5f, 0.5f, 0.9f}, small);
    EXPECT_EQ(screen_order(d.scene, d.uniforms, 10), (std::vector<std::uint32_t>{0, 1, 2}));
    const Draws e = draws_at({-0.5f, 0.5f, 0.9f}, small + 2);
    EXPECT_EQ(screen_order(e.scene, e.uniforms, 10), (std::vector<std::uint32_t>{2, 1, 0}));
}

TEST(DrawOrder, EveryDrawOnceWhateverItsPlace) {
    std::vector<float> heights;
    for (int k = 0; k < 200; ++k) heights.push_back(std::sin(static_cast<float>(k)) * 3.0f);  // some above and below the window
    const Draws d = draws_at(heights, raster::Rasterizer::kItemTriangles);
    std::vector<std::uint32_t> order = screen_order(d.scene, d.uniforms, 45);
    ASSERT_EQ(order.size(), heights.size());
    const auto in_window = [&](std::uint32_t k) { return std::clamp(heights[k], -1.0f, 1.0f); };  // (clamped to its edges)
    for (std::size_t k = 1; k < order.size(); ++k)  // top first, to within a band (2 / 45 of the window's height)
        EXPECT_GE(in_window(order[k - 1]), in_window(order[k]) - 2.0f / 45.0f);
    std::sort(order.begin(), order.end());
    for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], k);
}

}  // namespace
}  // namespace tessera
