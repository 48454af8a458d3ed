// The SSAO variants the sweep compares: full-sphere kernel, no noise, half resolution and
// GTAO, checked on planes whose AO is known in closed form.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "scene/analytic_scenes.hpp"
#include "pipeline/renderer.hpp"
#include "reference/ray_scene.hpp"
#include "reference/reference_ao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"
#include "shaders_cpp/ssao_raymarch.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

TEST(SphereKernel, HalfItsSamplesLieBelowTheSurface) {
    const auto k = shaders::make_ssao_kernel(256, shaders::KernelShape::Sphere, 1);
    int below = 0;
    for (const auto& v : k) {
        below += v.z < 0.0f;
        EXPECT_LE(glm::length(v), 1.0f + 1e-6f);
    }
    EXPECT_GT(below, 256 * 35 / 100);
    EXPECT_LT(below, 256 * 65 / 100);
}

TEST(Noise, NoneIsOneRotationEverywhere) {
    for (const auto& v : shaders::make_constant_noise()) EXPECT_EQ(v, glm::vec3(1.0f, 0.0f, 0.0f));
}

RenderSettings ao_settings(AoMethod method, bool half = false) {
    RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.threads = 2;
    s.ssao.method = method;
    s.ssao.samples = 64;
    s.ssao.radius = 0.5f;
    s.ssao.half_resolution = half;
    s.blur = BlurMode::None;
    s.outputs = {"ssao", "position", "normal"};
    return s;
}

// Mean |AO - closed form| over the covered pixels of the floor-and-wall corner.
double corner_error(const FrameResult& f, const Scene& scene, const FrameCamera& cam, float radius) {
    const reference::RayScene rays(scene);
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < f.buffers.ssao->height(); ++y)
        for (int x = 0; x < f.buffers.ssao->width(); ++x) {
            const glm::vec4 vp = f.buffers.position->at(x, y);
            if (vp.w == 0.0f) continue;
            const auto sp = reference::surface_point(rays, glm::vec3(vp), f.buffers.normal->at(x, y), cam);
            const double d = sp.shading_normal.y > 0.5f ? sp.position.x : sp.position.y;
            sum += std::fabs(f.buffers.ssao->at(x, y) - test::floor_wall_ao(d, radius));
            ++n;
        }
    return sum / n;
}

// Each slice's closed-form arc, |n'| (cos n + n sin n) when nothing occludes, is 1 only on
// average over slice directions: a few jittered slices per pixel estimate it with a few per
// cent of noise (which the blur removes), and the image mean is 1.
TEST(Gtao, AnOpenPlaneIsUnoccluded) {
    Scene s;
    s.source = "plane";
    test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100});
    s.cameras.push_back(test::look_at({0.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}));
    for (bool half : {false, true}) {
        const FrameResult f = render_frame(s, ao_settings(AoMethod::Gtao, half));
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < f.buffers.ssao->height(); ++y)
            for (int x = 0; x < f.buffers.ssao->width(); ++x) {
                if (f.buffers.position->at(x, y).w == 0.0f) continue;
                ASSERT_GE(f.buffers.ssao->at(x, y), 0.8f) << "pixel " << x << "," << y << (half ? " (half)" : "");
                sum += f.buffers.ssao->at(x, y), ++n;
            }
        EXPECT_NEAR(sum / n, 1.0, 0.02) << (half ? "half" : "full");
    }
}

// GTAO estimates cosine-weighted AO, so on the corner it should track the closed form far more
// closely than the lecture's kernel, which estimates a volume fraction instead.
TEST(Gtao, TracksTheClosedFormInACorner) {
    const Scene s = test::floor_and_wall();
    const RenderSettings gs = ao_settings(AoMethod::Gtao), ks = ao_settings(AoMethod::Kernel);
    const double gtao = corner_error(render_frame(s, gs), s, resolve_camera(s, gs), 0.5f);
    const double kernel = corner_error(render_frame(s, ks), s, resolve_camera(s, ks), 0.5f);
    EXPECT_LT(gtao, 0.05) << "GTAO mean error against the closed form; kernel " << kernel;
    EXPECT_LT(gtao, kernel) << "GTAO " << gtao << " vs kernel " << kernel;
}

// Nothing within the radius of an open plane: every ray gets through, at every pixel (no
// self-occlusion by the plane's own depth, at any angle the camera sees it at).
TEST(RayMarch, AnOpenPlaneIsUnoccluded) {
    Scene s;
    s.source = "plane";
    test::add_quad(s, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100});
    s.cameras.push_back(test::look_at({0.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}));
    for (bool half : {false, true}) {
        const FrameResult f = render_frame(s, ao_settings(AoMethod::RayMarch, half));
        int covered = 0, darkened = 0;
        for (int y = 0; y < f.buffers.ssao->height(); ++y)
            for (int x = 0; x < f.buffers.ssao->width(); ++x) {
                if (f.buffers.position->at(x, y).w == 0.0f) continue;
                ++covered;
                darkened += f.buffers.ssao->at(x, y) < 1.0f;
            }
        EXPECT_GT(covered, 1000);
        EXPECT_LE(darkened, covered / 100) << (half ? "half" : "full") << ": pixels darkened on an open plane";
    }
}

// The ray march estimates the cosine-weighted AO within the radius, the closed form of the
// corner, at least as closely as GTAO and far more closely than the lecture's kernel.
TEST(RayMarch, TracksTheClosedFormInACorner) {
    const Scene s = test::floor_and_wall();
    const RenderSettings rs = ao_settings(AoMethod::RayMarch), ks = ao_settings(AoMethod::Kernel);
    const double march = corner_error(render_frame(s, rs), s, resolve_camera(s, rs), 0.5f);
    const double kernel = corner_error(render_frame(s, ks), s, resolve_camera(s, ks), 0.5f);
    EXPECT_LT(march, 0.04) << "ray march mean error against the closed form; kernel " << kernel;
    EXPECT_LT(march, 0.5 * kernel) << "ray march " << march << " vs kernel " << kernel;
}

TEST(RayMarch, BudgetSplitsSamplesIntoRaysAndSteps) {
    for (int samples : {1, 4, 8, 16, 32, 64, 256, 1024}) {
        int rays = 0, steps = 0;
        shaders::raymarch_budget(samples, rays, steps);
        EXPECT_GE(rays, steps) << samples;
        EXPECT_EQ(rays * steps, samples) << samples;
    }
    // Equal cosine-weighted solid angles: the directions' mean cos(theta) is 2/3, as the
    // cosine density's is, and each is a unit vector above the surface.
    const auto d = shaders::make_raymarch_directions(256);
    double mean_z = 0.0;
    for (const glm::vec3& v : d) {
        EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
        EXPECT_GT(v.z, 0.0f);
        mean_z += v.z / 256.0;
    }
    EXPECT_NEAR(mean_z, 2.0 / 3.0, 2e-3);
}

TEST(RayMarch, LeavesOutTheKernel) {
    const Scene s = test::floor_and_wall();
    const FrameResult f = render_frame(s, ao_settings(AoMethod::RayMarch));
    EXPECT_FALSE(f.buffers.ssao_kernel.has_value());
    EXPECT_TRUE(f.buffers.ssao_view_z.has_value());
}

TEST(HalfResolution, StaysCloseToFullResolution) {
    const Scene s = test::floor_and_wall();
    const FrameResult full = render_frame(s, ao_settings(AoMethod::Kernel));
    const FrameResult half = render_frame(s, ao_settings(AoMethod::Kernel, true));
    ASSERT_EQ(half.buffers.ssao->width(), 96);
    const RenderSettings ks = ao_settings(AoMethod::Kernel);
    const double e_full = corner_error(full, s, resolve_camera(s, ks), 0.5f);
    const double e_half = corner_error(half, s, resolve_camera(s, ks), 0.5f);
    EXPECT_LT(std::fabs(e_half - e_full), 0.05) << "full " << e_full << " half " << e_half;
    // It does half the work: only the pixels of the half-resolution grid run the shader.
    double diff = 0.0;
    for (std::size_t i = 0; i < full.buffers.ssao->texels().size(); ++i)
        diff += std::fabs(full.buffers.ssao->texels()[i] - half.buffers.ssao->texels()[i]);
    EXPECT_GT(diff, 0.0) << "half resolution gave exactly the full-resolution image";
}

// Every method's half-resolution frame upsamples on the lanes, to the bits of the scalar
// instantiation (--scalar-shaders), with the grid's depth buffer reported.
TEST(HalfResolution, UpsamplesOnTheLanesToTheScalarBits) {
    const Scene s = test::floor_and_wall();
    for (AoMethod m : {AoMethod::Kernel, AoMethod::Gtao, AoMethod::RayMarch}) {
        SCOPED_TRACE(ao_method_name(m));
        RenderSettings rs = ao_settings(m, true);
        rs.width = 97, rs.height = 71;  // odd: the grid's last column and row stand alone
        const FrameResult wide = render_frame(s, rs);
        rs.scalar_shaders = true;
        const FrameResult scalar = render_frame(s, rs);
        EXPECT_EQ(wide.report.shader_path("ssao_upsample"), simd::isa_name(simd::available_isas().front()));
        EXPECT_EQ(scalar.report.shader_path("ssao_upsample"), "scalar");
        EXPECT_TRUE(wide.buffers.ssao_view_z.has_value()) << "the upsampling reads the depth buffer";
        ASSERT_EQ(wide.buffers.ssao->bytes(), scalar.buffers.ssao->bytes());
        EXPECT_EQ(std::memcmp(wide.buffers.ssao->data(), scalar.buffers.ssao->data(), wide.buffers.ssao->bytes()), 0);
    }
}

TEST(Gtao, LeavesOutTheKernel) {
    const Scene s = test::floor_and_wall();
    const FrameResult f = render_frame(s, ao_settings(AoMethod::Gtao));
    EXPECT_FALSE(f.buffers.ssao_kernel.has_value());
    EXPECT_TRUE(f.buffers.ssao_noise.has_value());
    for (const auto& b : f.report.buffers) EXPECT_NE(b.name, "ssao_kernel");
}

}  // namespace
}  // namespace tessera
