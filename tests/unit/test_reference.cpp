// The ray-traced references against answers known in closed form: ambient occlusion of an
// open plane and of a floor meeting a wall, and the white furnace for the path tracer.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "scene/analytic_scenes.hpp"
#include "core/color.hpp"
#include "core/thread_pool.hpp"
#include "image_checks.hpp"
#include "pipeline/renderer.hpp"
#include "reference/path_tracer.hpp"
#include "reference/reference_ao.hpp"
#include "reference/visible_occluders.hpp"
#include "scene/cornell.hpp"

namespace tessera {
namespace {

struct GBuffer {
    FrameResult frame;
    FrameCamera camera;
};

GBuffer gbuffer(const Scene& scene, int w, int h) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.threads = 2;
    s.ssao.enabled = false;
    s.outputs = {"position", "normal"};
    return {render_frame(scene, s), resolve_camera(scene, s)};
}

reference::AoImage trace_ao(const Scene& scene, const GBuffer& g, reference::ReferenceAoSettings settings, unsigned threads = 2) {
    ThreadPool pool(threads);
    const reference::RayScene rays(scene);
    return reference::reference_ao(rays, *g.frame.buffers.position, *g.frame.buffers.normal, g.camera, settings, pool);
}

// A wall in front of the left half of a back plane, and a plane far outside the image: the
// camera sees the back plane's right half only.
Scene hidden_and_visible() {
    Scene s;
    s.source = "hidden_and_visible";
    test::add_quad(s, {-1, -1, 0}, {1, 0, 0}, {0, 2, 0});     // the wall, x in [-1, 0]
    test::add_quad(s, {-1, -1, -1}, {2, 0, 0}, {0, 2, 0});    // the back plane, x in [-1, 1]
    test::add_quad(s, {50, -1, -1}, {1, 0, 0}, {0, 2, 0});    // off the screen
    s.cameras.push_back(test::look_at({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, 40.0f));
    return s;
}

TEST(VisibleOccluders, CountOnlyWhatTheCameraSees) {
    const Scene s = hidden_and_visible();
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    const reference::RayScene rays(s);
    const reference::VisibleOccluders visible(rays, resolve_camera(s, settings));
    EXPECT_TRUE(visible.seen({0.5f, 0.0f, -1.0f}));    // the back plane's right half
    EXPECT_FALSE(visible.seen({-0.5f, 0.0f, -1.0f}));  // behind the wall
    EXPECT_TRUE(visible.seen({-0.5f, 0.0f, 0.0f}));    // the wall itself
    EXPECT_FALSE(visible.seen({50.5f, 0.0f, -1.0f}));  // outside the image
    const glm::vec3 back(0.0f, 0.0f, -1.0f);
    for (float x : {-0.5f, 0.5f, 50.5f}) EXPECT_TRUE(rays.occluded({x, 0.0f, -0.5f}, back, 0.0f, 1.0f)) << x;
    EXPECT_TRUE(visible.occluded({0.5f, 0.0f, -0.5f}, back, 0.0f, 1.0f));
    EXPECT_FALSE(visible.occluded({-0.5f, 0.0f, -0.5f}, back, 0.0f, 1.0f)) << "a hidden surface blocked the ray";
    EXPECT_FALSE(visible.occluded({50.5f, 0.0f, -0.5f}, back, 0.0f, 1.0f)) << "a surface outside the image blocked the ray";
    // A ray that meets the wall first is blocked by it.
    EXPECT_TRUE(visible.occluded({-0.5f, 0.0f, 0.5f}, back, 0.0f, 2.0f)) << "the wall is seen";
}

// The same rays against fewer occluders: no pixel of the restricted truth is darker than the
// truth, and in the Cornell box (whose blocks hide parts of the floor and walls) some are lighter.
TEST(VisibleOccluders, TheRestrictedTruthIsNowhereDarker) {
    const Scene s = make_cornell_box();
    const GBuffer g = gbuffer(s, 80, 60);
    ThreadPool pool(2);
    const reference::RayScene rays(s);
    const reference::ReferenceAoSettings ref{64, 0.1f, reference::AoWeighting::Cosine, 1};
    const auto all = reference::reference_ao(rays, *g.frame.buffers.position, *g.frame.buffers.normal, g.camera, ref, pool);
    const auto seen = reference::reference_ao(rays, *g.frame.buffers.position, *g.frame.buffers.normal, g.camera, ref, pool,
                                              reference::AoOccluders::Visible);
    int lighter = 0;
    for (int y = 0; y < all.height(); ++y)
        for (int x = 0; x < all.width(); ++x) {
            ASSERT_GE(seen.at(x, y).x, all.at(x, y).x) << "pixel " << x << "," << y;
            lighter += seen.at(x, y).x > all.at(x, y).x;
        }
    EXPECT_GT(lighter, 0);
    EXPECT_LT(lighter, all.width() * all.height() / 4);
}

TEST(ReferenceAo, AnOpenPlaneIsUnoccluded) {
    Scene s;
    s.source = "plane";
    test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100});
    s.cameras.push_back(test::look_at({0.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}));
    const GBuffer g = gbuffer(s, 48, 32);
    for (auto weighting : {reference::AoWeighting::Cosine, reference::AoWeighting::Uniform}) {
        const reference::AoImage ao = trace_ao(s, g, {64, 0.5f, weighting, 1});
        int covered = 0;
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x) {
                if (g.frame.buffers.position->at(x, y).w == 0.0f) continue;
                ++covered;
                ASSERT_EQ(ao.at(x, y).x, 1.0f) << "pixel " << x << "," << y << " is occluded on an open plane";
                ASSERT_EQ(ao.at(x, y).y, 0.0f);
            }
        EXPECT_GT(covered, 48 * 32 / 2);
    }
}

// Every pixel of the floor-and-wall corner against the closed form, in units of its own
// standard error: 99 % within 3 sigma, and the mean z-score near 0 (no bias).
TEST(ReferenceAo, FloorMeetingAWallMatchesTheClosedForm) {
    const Scene s = test::floor_and_wall();
    const GBuffer g = gbuffer(s, 64, 48);
    constexpr float kRadius = 0.5f;
    constexpr int kRays = 256;
    const reference::AoImage ao = trace_ao(s, g, {kRays, kRadius, reference::AoWeighting::Cosine, 7});
    const reference::RayScene rays(s);
    int n = 0, within = 0, partial = 0;
    double z_sum = 0.0;
    for (int y = 0; y < ao.height(); ++y)
        for (int x = 0; x < ao.width(); ++x) {
            const glm::vec4 vp = g.frame.buffers.position->at(x, y);
            if (vp.w == 0.0f) continue;
            const auto sp = reference::surface_point(rays, glm::vec3(vp), g.frame.buffers.normal->at(x, y), g.camera);
            const bool floor = sp.shading_normal.y > 0.5f;
            const double d = floor ? sp.position.x : sp.position.y;  // distance to the other plane
            const double expected = test::floor_wall_ao(d, kRadius);
            const double sigma = std::sqrt(expected * (1.0 - expected) / kRays);
            const double err = ao.at(x, y).x - expected;
            ++n;
            if (sigma == 0.0) {
                within += err == 0.0;
                continue;
            }
            ++partial;
            z_sum += err / sigma;
            within += std::fabs(err) <= 3.0 * sigma + 1e-6;
        }
    ASSERT_GT(partial, 500) << "the camera should see many partly occluded pixels";
    EXPECT_GE(static_cast<double>(within) / n, 0.99) << within << " of " << n << " pixels within 3 standard errors";
    EXPECT_LT(std::fabs(z_sum / partial), 0.15) << "mean z-score " << z_sum / partial << ": the estimator is biased";
}

TEST(ReferenceAo, TheReportedStandardErrorMatchesTheSpreadBetweenSeeds) {
    const Scene s = test::floor_and_wall();
    const GBuffer g = gbuffer(s, 32, 24);
    const reference::AoImage a = trace_ao(s, g, {64, 0.5f, reference::AoWeighting::Cosine, 1});
    const reference::AoImage b = trace_ao(s, g, {64, 0.5f, reference::AoWeighting::Cosine, 2});
    double diff2 = 0.0, se2 = 0.0;
    for (std::size_t i = 0; i < a.texels().size(); ++i) {
        const double d = a.texels()[i].x - b.texels()[i].x;
        diff2 += d * d;
        se2 += a.texels()[i].y * a.texels()[i].y + b.texels()[i].y * b.texels()[i].y;
    }
    ASSERT_GT(se2, 0.0);
    // E[(a - b)^2] = var(a) + var(b): the ratio is 1 up to sampling noise.
    EXPECT_NEAR(diff2 / se2, 1.0, 0.15);
}

TEST(ReferenceAo, BitIdenticalForAnyThreadCount) {
    const Scene s = make_cornell_box();
    const GBuffer g = gbuffer(s, 40, 30);
    const reference::AoImage one = trace_ao(s, g, {32, 0.1f, reference::AoWeighting::Cosine, 3}, 0);
    const reference::AoImage four = trace_ao(s, g, {32, 0.1f, reference::AoWeighting::Cosine, 3}, 4);
    EXPECT_EQ(std::memcmp(one.data(), four.data(), one.texels().size() * sizeof(glm::vec2)), 0);
}

// ---- the path tracer -------------------------------------------------------------------

ImageRGB32F trace(const Scene& scene, int w, int h, const reference::PathTraceSettings& pt, unsigned threads = 2) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    ThreadPool pool(threads);
    const reference::RayScene rays(scene);
    return reference::path_trace(rays, resolve_camera(scene, s), w, h, pt, pool);
}

// A closed sphere whose every facet emits Le and reflects albedo rho: every pixel sees
// Le (1 + rho + rho^2 + ...) = Le / (1 - rho), in any closed enclosure. Tests emission,
// next-event estimation to area lights, the bounce weights and Russian roulette together.
// (A sphere rather than a box: inside a sphere cos x cos / d^2 is the constant 1 / 4R^2, so
// the estimator has no heavy tail from the corners and a few samples suffice.)
TEST(PathTracer, WhiteFurnaceInAClosedEmittingSphere) {
    Scene s;
    s.source = "furnace";
    Material m;
    m.base_color = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    m.emissive = glm::vec3(1.0f);
    s.materials.push_back(m);
    s.meshes.push_back(test::inward_sphere(2.0f, 48, 24));
    s.meshes.back().material = 0;
    s.instances.push_back({0, glm::mat4(1.0f), "sphere"});
    s.cameras.push_back(test::look_at({0.0f, 0.0f, 0.0f}, {0.3f, -0.2f, -1.0f}, 90.0f));
    reference::PathTraceSettings pt;
    pt.spp = 64;
    pt.lights = reference::PathLights::Area;
    const ImageRGB32F img = trace(s, 24, 16, pt);
    double sum = 0.0;
    for (const glm::vec3& p : img.texels()) {
        ASSERT_TRUE(std::isfinite(p.x));
        EXPECT_NEAR(p.x, 2.0, 0.25) << "a pixel far from Le / (1 - rho) = 2";
        sum += p.x + p.y + p.z;
    }
    EXPECT_NEAR(sum / (3.0 * static_cast<double>(img.texels().size())), 2.0, 0.02);
}

// An open floor under a uniform sky of radiance E, with nothing else: every path bounces
// once and escapes, so every pixel is exactly albedo x E.
TEST(PathTracer, OpenFloorUnderAUniformSkyIsAlbedoTimesSky) {
    Scene s;
    s.source = "sky";
    Material m;
    m.base_color = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
    s.materials.push_back(m);
    test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100}, 0);
    s.cameras.push_back(test::look_at({0.0f, 1.0f, 2.0f}, {0.0f, 0.0f, 0.0f}));
    reference::PathTraceSettings pt;
    pt.spp = 4;
    pt.lights = reference::PathLights::Area;  // no emitters: the sky is the only light
    pt.environment = 2.0f;
    const ImageRGB32F img = trace(s, 32, 24, pt);
    int covered = 0;
    for (const glm::vec3& p : img.texels()) {
        if (p == glm::vec3(0.0f)) continue;  // the sky itself, seen by a camera ray, stays black
        ++covered;
        EXPECT_NEAR(p.x, 0.5f, 1e-6f);
        EXPECT_NEAR(p.y, 1.0f, 1e-6f);
        EXPECT_NEAR(p.z, 1.5f, 1e-6f);
    }
    EXPECT_GT(covered, 32 * 24 / 3);
}

double rmse(const ImageRGB32F& a, const ImageRGB32F& b) {
    double sq = 0.0;
    for (std::size_t i = 0; i < a.texels().size(); ++i) {
        const glm::vec3 d = a.texels()[i] - b.texels()[i];
        sq += glm::dot(d, d);
    }
    return std::sqrt(sq / (3.0 * static_cast<double>(a.texels().size())));
}

// Monte Carlo error falls as 1/sqrt(spp): 16x the samples, 1/4 the error (against a
// render with many more samples and another seed).
TEST(PathTracer, ErrorFallsAsOneOverSqrtSpp) {
    const Scene s = make_cornell_box();
    reference::PathTraceSettings pt;
    pt.lights = reference::PathLights::Area;
    pt.spp = 1024;
    pt.seed = 100;
    const ImageRGB32F ref = trace(s, 24, 18, pt);
    pt.seed = 1;
    pt.spp = 4;
    const double e4 = rmse(trace(s, 24, 18, pt), ref);
    pt.spp = 64;
    const double e64 = rmse(trace(s, 24, 18, pt), ref);
    // Expected ratio with the reference's own noise: sqrt((1/4 + 1/1024) / (1/64 + 1/1024)) = 3.9.
    EXPECT_GT(e4 / e64, 3.0) << "e4 " << e4 << " e64 " << e64;
    EXPECT_LT(e4 / e64, 5.0) << "e4 " << e4 << " e64 " << e64;
}

TEST(PathTracer, BitIdenticalForAnyThreadCount) {
    const Scene s = make_cornell_box();
    reference::PathTraceSettings pt;
    pt.spp = 8;
    const ImageRGB32F a = trace(s, 32, 24, pt, 0), b = trace(s, 32, 24, pt, 4);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.bytes()), 0);
    EXPECT_EQ(test::count_nonfinite(a), 0);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// glTF's BRDF in the path tracer is the lighting shader's: a metal floor under one
// directional light and a black sky has no indirect light, so every path's radiance is the
// direct term f(l, v) E (n.l), exactly what the deferred pass computes with no ambient term.
TEST(PathTracer, AMetalUnderOneLightIsTheDeferredPassesDirectTerm) {
    Scene s;
    s.source = "metal floor";
    Material m;
    // Colours the G-buffer's 8-bit sRGB albedo holds exactly, so both see the same F0.
    const float* srgb = srgb8_to_linear_table();
    m.base_color = glm::vec4(srgb[243], srgb[200], srgb[150], 1.0f);
    m.metallic = 1.0f, m.roughness = 0.4f;
    s.materials.push_back(m);
    test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100}, 0);
    s.cameras.push_back(test::look_at({0.0f, 1.0f, 2.0f}, {0.0f, 0.0f, -1.0f}));
    Light sun;
    sun.type = Light::Type::Directional;
    sun.intensity = 683.0f * 2.0f;  // lux: 2 W/m^2
    sun.direction = glm::normalize(glm::vec3(0.0f, -1.0f, 0.6f));  // toward the camera: a highlight
    s.lights.push_back(sun);
    RenderSettings rs;
    rs.width = 32, rs.height = 24, rs.threads = 1, rs.ambient = 0.0f, rs.ssao.enabled = false;
    rs.outputs = {"lighting"};
    const FrameResult deferred = render_frame(s, rs);
    reference::PathTraceSettings pt;
    pt.spp = 2;
    pt.lights = reference::PathLights::Punctual;
    const ImageRGB32F traced = trace(s, rs.width, rs.height, pt);
    int compared = 0;
    for (int y = rs.height / 2; y < rs.height; ++y)
        for (int x = 0; x < rs.width; ++x) {
            const glm::vec3 a = deferred.buffers.lighting->at(x, y), b = traced.at(x, y);
            if (a == glm::vec3(0.0f)) continue;
            ++compared;
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 2e-3f * std::max(1.0f, a[c])) << x << "," << y;
        }
    EXPECT_GT(compared, rs.width * rs.height / 3);
}

// Alpha in the path tracer: a MASK quad whose alpha is under the cutoff lets every ray through
// to the floor behind it; a BLEND quad of alpha 0.25 passes 3/4 of them (stochastic
// transparency), so the pixel converges to the "over" of the two.
TEST(PathTracer, CutOutAndBlendedSurfacesLetRaysThrough) {
    for (const AlphaMode mode : {AlphaMode::Mask, AlphaMode::Blend}) {
        Scene s;
        s.source = "alpha";
        Material floor;
        floor.base_color = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
        Material veil;
        veil.base_color = glm::vec4(1.0f, 1.0f, 1.0f, 0.25f);
        veil.alpha_mode = mode;
        s.materials = {floor, veil};
        test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100}, 0);
        test::add_quad(s, {-50, 0.5f, 50}, {100, 0, 0}, {0, 0, -100}, 1);  // above the floor, under the camera
        s.cameras.push_back(test::look_at({0.0f, 2.0f, 0.5f}, {0.0f, 0.0f, 0.0f}));
        reference::PathTraceSettings pt;
        pt.spp = mode == AlphaMode::Mask ? 2 : 2048;
        pt.lights = reference::PathLights::Area;  // no emitters: the sky lights it
        pt.environment = 1.0f;
        const glm::vec3 p = trace(s, 4, 4, pt).at(2, 2);
        // Each surface, open to the sky above, reflects its albedo; under the veil the floor
        // sees the veil's underside as well, but a cut-out (MASK) veil is not there at all.
        if (mode == AlphaMode::Mask) EXPECT_NEAR(p.x, 0.2f, 1e-5f);
        else EXPECT_GT(p.x, 0.25f * 1.0f + 0.75f * 0.2f - 0.05f);
    }
}

}  // namespace
}  // namespace tessera
