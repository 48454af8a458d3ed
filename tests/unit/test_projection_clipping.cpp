// Projection matrices (glTF's definitions) and homogeneous clipping.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "raster/clipper.hpp"
#include "raster/fixed_point.hpp"
#include "scene/scene.hpp"

namespace tessera {
namespace {

TEST(Projection, FinitePerspectiveMatchesGlm) {
    Camera c;
    c.yfov = 0.9f;
    c.znear = 0.25f;
    c.zfar = 40.0f;
    const glm::mat4 p = c.projection(16.0f / 9.0f);
    const glm::mat4 ref = glm::perspective(0.9f, 16.0f / 9.0f, 0.25f, 40.0f);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(p[i][j], ref[i][j], 1e-6f) << i << "," << j;
}

TEST(Projection, NearAndFarMapToMinusOneAndOne) {
    Camera c;
    c.znear = 0.1f;
    c.zfar = 10.0f;
    const glm::mat4 p = c.projection(1.0f);
    const glm::vec4 n = p * glm::vec4(0, 0, -0.1f, 1), f = p * glm::vec4(0, 0, -10.0f, 1);
    EXPECT_NEAR(n.z / n.w, -1.0f, 1e-5f);
    EXPECT_NEAR(f.z / f.w, 1.0f, 1e-5f);
    EXPECT_GT(n.w, 0.0f);
}

TEST(Projection, InfiniteFarStaysInsideForAnyDistance) {
    Camera c;
    c.znear = 0.1f;  // zfar = infinity by default
    const glm::mat4 p = c.projection(1.0f);
    for (float d : {0.1f, 1.0f, 1e3f, 1e6f, 1e20f}) {
        const glm::vec4 v = p * glm::vec4(0, 0, -d, 1);
        EXPECT_LE(v.z, v.w) << d;
        EXPECT_GE(v.z, -v.w * 1.00001f) << d;
    }
}

TEST(Projection, OrthographicMapsMagnificationToUnitSquare) {
    Camera c;
    c.type = Camera::Type::Orthographic;
    c.xmag = 3.0f;
    c.ymag = 2.0f;
    c.znear = 1.0f;
    c.zfar = 5.0f;
    const glm::mat4 p = c.projection(1.0f);
    const glm::vec4 v = p * glm::vec4(3.0f, -2.0f, -1.0f, 1.0f);
    EXPECT_NEAR(v.x, 1.0f, 1e-6f);
    EXPECT_NEAR(v.y, -1.0f, 1e-6f);
    EXPECT_NEAR(v.z, -1.0f, 1e-6f);
    EXPECT_NEAR((p * glm::vec4(0, 0, -5.0f, 1)).z, 1.0f, 1e-6f);
}

TEST(Projection, DefaultCameraSeesTheWholeBounds) {
    Bounds b;
    b.min = glm::vec3(-3, 10, -1);
    b.max = glm::vec3(5, 12, 2);
    const Camera c = default_camera(b);
    const glm::mat4 vp = c.projection(1.0f) * glm::mat4(c.view());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
        const glm::vec4 clip = vp * glm::vec4(corner, 1.0f);
        EXPECT_LE(std::fabs(clip.x), clip.w);
        EXPECT_LE(std::fabs(clip.y), clip.w);
        EXPECT_LE(std::fabs(clip.z), clip.w);
    }
}

raster::ClipScratch triangle(glm::vec4 a, glm::vec4 b, glm::vec4 c) {
    raster::ClipScratch s;
    for (const auto& v : {a, b, c}) {
        s.in.push_back({v, s.varyings.size()});
        s.varyings.push_back(v.w);  // one varying: w itself, linear in clip space
    }
    return s;
}

TEST(Clipping, ClassifiesInsideOutsideAndCrossing) {
    const raster::ClipPlanes planes{8.0f, 8.0f};
    using raster::ClipResult;
    EXPECT_EQ(raster::classify({0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}, planes), ClipResult::Inside);
    EXPECT_EQ(raster::classify({0, 0, -3, 1}, {0.5f, 0, -3, 1}, {0, 0.5f, -3, 1}, planes), ClipResult::Outside);
    EXPECT_EQ(raster::classify({0, 0, -3, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}, planes), ClipResult::Clipped);
    // Beyond the viewport's right side but inside the guard band: no clipping, just reject.
    EXPECT_EQ(raster::classify({2, 0, 0, 1}, {3, 0, 0, 1}, {2, 1, 0, 1}, planes), ClipResult::Outside);
    // Poking out of the viewport but inside the guard band: left to the scissor.
    EXPECT_EQ(raster::classify({0, 0, 0, 1}, {3, 0, 0, 1}, {0, 1, 0, 1}, planes), ClipResult::Inside);
    // Out of the guard band: clipped.
    EXPECT_EQ(raster::classify({0, 0, 0, 1}, {30, 0, 0, 1}, {0, 1, 0, 1}, planes), ClipResult::Clipped);
}

TEST(Clipping, NearPlaneCrossingLeavesPositiveW) {
    const raster::ClipPlanes planes{8.0f, 8.0f};
    // A vertex behind the camera (w < 0) and two in front.
    auto s = triangle({0, 0, 2, -1}, {1, 0, 0, 2}, {0, 1, 0, 2});
    raster::clip_polygon(s, 1, planes);
    ASSERT_EQ(s.in.size(), 4u) << "one vertex cut off a triangle leaves a quadrilateral";
    for (const auto& v : s.in) {
        EXPECT_GE(v.clip.z + v.clip.w, -1e-6f);
        EXPECT_GT(v.clip.w, 0.0f);
        // Varyings are interpolated linearly in clip space with the position.
        EXPECT_NEAR(s.varyings[v.varyings], v.clip.w, 1e-6f);
    }
}

TEST(Clipping, EntirelyBehindTheCameraLeavesNothing) {
    const raster::ClipPlanes planes{8.0f, 8.0f};
    EXPECT_EQ(raster::classify({0, 0, 2, -1}, {1, 0, 3, -2}, {0, 1, 2, -1}, planes), raster::ClipResult::Outside);
    auto s = triangle({0, 0, 2, -1}, {1, 0, 3, -2}, {0, 1, 2, -1});
    raster::clip_polygon(s, 1, planes);
    EXPECT_LT(s.in.size(), 3u);
}

TEST(Clipping, GuardBandKeepsWindowCoordinatesInFixedPointRange) {
    const float g = static_cast<float>(2.0 * raster::kGuardBandHalfExtent / 1280.0);
    const raster::ClipPlanes planes{g, g};
    auto s = triangle({-1e7f, -1e7f, 0, 1}, {1e7f, -1e7f, 0, 1}, {0, 1e7f, 0, 1});
    raster::clip_polygon(s, 1, planes);
    ASSERT_GE(s.in.size(), 3u);
    for (const auto& v : s.in) {
        EXPECT_LE(std::fabs(v.clip.x / v.clip.w), g * 1.0001f);
        EXPECT_LE(std::fabs(v.clip.y / v.clip.w), g * 1.0001f);
    }
}

}  // namespace
}  // namespace tessera
