// The texture unit: mip chains, the level of detail from UV derivatives, the filters, and the
// derivatives themselves (exact for a perspective-correct varying).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/color.hpp"
#include "core/rng.hpp"
#include "pipeline/renderer.hpp"
#include "raster/tile_visibility.hpp"
#include "reference/ray_scene.hpp"
#include "reference/reference_albedo.hpp"
#include "scene/mip_chain.hpp"
#include "scene/textured_plane.hpp"
#include "shaders_cpp/texture.hpp"

namespace tessera {
namespace {

Texture random_texture(int w, int h, std::uint64_t seed) {
    Texture t;
    t.width = w, t.height = h;
    Pcg32 rng(seed);
    for (int i = 0; i < w * h; ++i) t.texels.emplace_back(rng.next_float(), rng.next_float(), rng.next_float(), rng.next_float());
    return t;
}

glm::dvec4 mean(const std::vector<glm::vec4>& texels) {
    glm::dvec4 sum(0.0);
    for (const glm::vec4& t : texels) sum += glm::dvec4(t);
    return sum / static_cast<double>(texels.size());
}

TEST(MipChain, LevelSizesHalveDownToOneTexelAndKeepTheMean) {
    for (const auto& [w, h] : {std::pair{256, 256}, {64, 16}, {5, 3}, {7, 1}, {1, 9}, {100, 37}}) {
        Texture t = random_texture(w, h, 11);
        build_mip_chain(t);
        int lw = w, lh = h;
        const glm::dvec4 m0 = mean(t.texels);
        for (const TextureLevel& l : t.mips) {
            lw = std::max(1, lw / 2), lh = std::max(1, lh / 2);
            EXPECT_EQ(l.width, lw) << w << "x" << h;
            EXPECT_EQ(l.height, lh) << w << "x" << h;
            // A box filter over each texel's exact footprint keeps every texel's weight equal to
            // its area, so the mean of every level is the image's.
            const glm::dvec4 m = mean(l.texels);
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(m[c], m0[c], 2e-6) << w << "x" << h << " level " << l.width << "x" << l.height;
        }
        EXPECT_EQ(lw, 1);
        EXPECT_EQ(lh, 1);
        EXPECT_EQ(t.levels(), 1 + static_cast<int>(t.mips.size()));
    }
}

TEST(MipChain, EvenLevelsAreTwoByTwoAverages) {
    Texture t = random_texture(8, 4, 5);
    build_mip_chain(t);
    const TextureLevel& l1 = t.mips[0];
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            const auto at = [&](int i, int j) { return t.texels[static_cast<std::size_t>(j * 8 + i)]; };
            const glm::vec4 expect = 0.25f * (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
            for (int c = 0; c < 4; ++c) EXPECT_NEAR(l1.texels[static_cast<std::size_t>(y * 4 + x)][c], expect[c], 1e-6f);
        }
}

// A 256 x 256 texture whose level k is the constant k / 10 (a chain made by hand), so a
// lookup's value says which levels it read and how it blended them.
Texture level_coded_texture() {
    Texture t;
    t.width = t.height = 256;
    t.texels.assign(256 * 256, glm::vec4(0.0f));
    for (int k = 1, n = 128; n >= 1; ++k, n /= 2)
        t.mips.push_back({n, n, std::vector<glm::vec4>(static_cast<std::size_t>(n * n), glm::vec4(0.1f * static_cast<float>(k)))});
    return t;
}

TEST(TextureUnit, LevelOfDetailIsLog2OfTexelsPerPixel) {
    const Texture t = level_coded_texture();
    Sampler s;
    // 4 texels per pixel along x, 1 along y: lambda = log2(max) = 2 (OpenGL 4.6, 8.14.1).
    EXPECT_FLOAT_EQ(shaders::footprint(t, s, {4.0f / 256, 0}, {0, 1.0f / 256}).lod, 2.0f);
    EXPECT_FLOAT_EQ(shaders::footprint(t, s, {0, 1.0f / 256}, {0.5f / 256, 0}).lod, 0.0f);
    EXPECT_LT(shaders::footprint(t, s, {0.25f / 256, 0}, {0, 0.25f / 256}).lod, 0.0f);  // magnified
    // Anisotropic: 8 texels by 1 shares the long axis among 8 probes, each at lambda = 0; with at
    // most 4 probes each covers 2 texels: lambda = 1.
    s.max_anisotropy = 16;
    const shaders::Footprint f = shaders::footprint(t, s, {8.0f / 256, 0}, {0, 1.0f / 256});
    EXPECT_EQ(f.probes, 8);
    EXPECT_FLOAT_EQ(f.lod, 0.0f);
    EXPECT_FLOAT_EQ(f.probe_step.x, 1.0f / 256);
    s.max_anisotropy = 4;
    EXPECT_EQ(shaders::footprint(t, s, {8.0f / 256, 0}, {0, 1.0f / 256}).probes, 4);
    EXPECT_FLOAT_EQ(shaders::footprint(t, s, {8.0f / 256, 0}, {0, 1.0f / 256}).lod, 1.0f);
}

TEST(TextureUnit, TrilinearBlendsTheTwoLevelsAroundLambdaAndNearestPicksOne) {
    const Texture t = level_coded_texture();
    const float texels = std::exp2(2.25f);  // lambda = 2.25
    const glm::vec2 dx(texels / 256, 0), dy(0, texels / 256);
    Sampler s;
    s.mipmap = MipmapMode::Linear;
    EXPECT_NEAR(shaders::texture_grad({&t, s}, {0.3f, 0.6f}, dx, dy).x, 0.75f * 0.2f + 0.25f * 0.3f, 1e-6f);
    s.mipmap = MipmapMode::Nearest;
    EXPECT_NEAR(shaders::texture_grad({&t, s}, {0.3f, 0.6f}, dx, dy).x, 0.2f, 1e-6f);
    s.mipmap = MipmapMode::None;  // LINEAR without mipmaps: level 0 however far away
    EXPECT_EQ(shaders::texture_grad({&t, s}, {0.3f, 0.6f}, dx, dy).x, 0.0f);
    // Far beyond the last level: the 1x1 level, no read past the chain.
    s.mipmap = MipmapMode::Linear;
    EXPECT_NEAR(shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {1e6f, 0}, {0, 1e6f}).x, 0.8f, 1e-6f);  // level 8, 1x1
}

TEST(TextureUnit, MagnificationUsesTheMagFilterAtLevelZero) {
    Texture t = random_texture(4, 4, 3);
    build_mip_chain(t);
    Sampler s;
    s.mag_filter = Filter::Nearest;
    const glm::vec4 v = shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {0.01f, 0}, {0, 0.01f});
    EXPECT_EQ(v, t.texels[2 * 4 + 1]);  // texel (1, 2): floor(0.3 * 4), floor(0.6 * 4)
    // Zero derivatives (GBufferFragmentInput's default) are magnification too.
    EXPECT_EQ(shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {0, 0}, {0, 0}), v);
}

// A footprint 2.5 texels long and 0.5 wide is minified even though each of its 5 probes reads
// level 0: the lookup is their average, not one bilinear tap at the centre.
TEST(TextureUnit, AnisotropicProbesAtLevelZeroStillAverageTheFootprint) {
    Texture t = random_texture(64, 64, 4);
    build_mip_chain(t);
    Sampler s;
    s.max_anisotropy = 16;
    const glm::vec2 uv(0.41f, 0.37f), dx(2.5f / 64, 0), dy(0, 0.5f / 64);
    const shaders::Footprint f = shaders::footprint(t, s, dx, dy);
    ASSERT_EQ(f.probes, 5);
    ASSERT_LT(f.lod, 0.0f);
    glm::vec4 expect(0.0f);
    for (int i = 0; i < 5; ++i) expect += shaders::sample_level(t, s, 0, uv + (static_cast<float>(i) - 2.0f) * f.probe_step, Filter::Linear);
    expect /= 5.0f;
    const glm::vec4 got = shaders::texture_grad({&t, s}, uv, dx, dy);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], expect[c], 1e-6f);
}

TEST(TextureUnit, NonFiniteCoordinatesAndDerivativesGiveAFiniteColour) {
    Texture t = random_texture(16, 16, 9);
    build_mip_chain(t);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Sampler s;
    s.max_anisotropy = 16;
    for (const glm::vec2 uv : {glm::vec2(nan, 0.5f), glm::vec2(inf, -inf), glm::vec2(1e30f, 3.0f), glm::vec2(0.5f)})
        for (const glm::vec2 d : {glm::vec2(nan), glm::vec2(inf, 0), glm::vec2(0, 1e30f), glm::vec2(1e-30f), glm::vec2(0.1f, 0)}) {
            const glm::vec4 v = shaders::texture_grad({&t, s}, uv, d, glm::vec2(d.y, d.x));
            for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(v[c])) << uv.x << "," << uv.y << " d " << d.x << "," << d.y;
        }
}

// The exact perspective-correct varying at a continuous window position, in double.
double varying_at(const raster::SetupTriangle& t, const double c[3], double px, double py) {
    double p[3], sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        const double e = static_cast<double>(t.x[b] - t.x[a]) * (py - static_cast<double>(t.y[a])) -
                         static_cast<double>(t.y[b] - t.y[a]) * (px - static_cast<double>(t.x[a]));
        p[i] = e / static_cast<double>(t.area) * t.inv_w[i];
        sum += p[i];
    }
    return (p[0] * c[0] + p[1] * c[1] + p[2] * c[2]) / sum;
}

TEST(VaryingDerivatives, EqualTheDerivativeOfThePerspectiveCorrectInterpolant) {
    Pcg32 rng(21);
    const raster::Viewport vp{640, 480, false};
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        // A triangle with corners at very different depths (w from 0.2 to 50), seen in perspective.
        glm::vec4 clip[3];
        for (glm::vec4& v : clip) {
            const float w = 0.2f + 50.0f * rng.next_float() * rng.next_float();
            v = {(rng.next_float() * 2 - 1) * w, (rng.next_float() * 2 - 1) * w, 0.5f * w, w};
        }
        raster::SetupTriangle t;
        int order[3];
        if (raster::setup_triangle(clip[0], clip[1], clip[2], vp, raster::CullMode::None, raster::FrontFace::CounterClockwise, t,
                                   order) != raster::SetupResult::Ok)
            continue;
        const float corner[3] = {rng.next_float() * 10 - 5, rng.next_float() * 10 - 5, rng.next_float() * 10 - 5};
        const double cd[3] = {corner[0], corner[1], corner[2]};
        const shaders::TriangleGradients g = raster::triangle_gradients(t);
        const double inv_area = 1.0 / static_cast<double>(t.area);
        for (int k = 0; k < 20; ++k) {
            const int x = t.min_x + static_cast<int>(rng.next_float() * static_cast<float>(t.max_x - t.min_x + 1));
            const int y = t.min_y + static_cast<int>(rng.next_float() * static_cast<float>(t.max_y - t.min_y + 1));
            const std::int64_t px = x * raster::kSubpixelScale + raster::kHalfPixel, py = y * raster::kSubpixelScale + raster::kHalfPixel;
            bool inside = true;
            for (int i = 0; i < 3; ++i) inside = inside && raster::edge_value(t, i, px, py) > 0;
            if (!inside) continue;
            float v[3];
            const raster::Fragment f = raster::shade_point(t, inv_area, x, y, 0.5f, corner, 1, v);
            const float u = f.varyings[0];
            const float dudx = shaders::interpolate_derivative(f.barycentric[0], f.barycentric[1], f.barycentric[2], g.dq_dx, g.clip_w,
                                                               corner[0], corner[1], corner[2], u);
            const float dudy = shaders::interpolate_derivative(f.barycentric[0], f.barycentric[1], f.barycentric[2], g.dq_dy, g.clip_w,
                                                               corner[0], corner[1], corner[2], u);
            // Central differences of the exact interpolant, a hundredth of a pixel apart.
            const double h = 0.01 * static_cast<double>(raster::kSubpixelScale);
            const double sx = static_cast<double>(px), sy = static_cast<double>(py);
            const double ex = (varying_at(t, cd, sx + h, sy) - varying_at(t, cd, sx - h, sy)) / 0.02;
            const double ey = (varying_at(t, cd, sx, sy + h) - varying_at(t, cd, sx, sy - h)) / 0.02;
            const double scale = std::max({std::fabs(ex), std::fabs(ey), 1e-3});
            EXPECT_NEAR(dudx, ex, 1e-3 * scale) << "trial " << trial << " pixel " << x << "," << y;
            EXPECT_NEAR(dudy, ey, 1e-3 * scale) << "trial " << trial << " pixel " << x << "," << y;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

// On the texture-filtering plane, against the supersampled truth: trilinear beats bilinear
// (which aliases in the distance), and anisotropic filtering beats trilinear (which blurs
// there). The figures are docs/error-vs-runtime.md's table; this checks their order.
TEST(TextureFiltering, EachFilterIsCloserToTheSupersampledTruthThanTheSimplerOne) {
    const Scene scene = make_textured_plane();
    RenderSettings s;
    s.width = 192, s.height = 108, s.threads = 2;
    ThreadPool pool(2);
    const reference::RayScene rays(scene);
    const ImageRGB32F truth = reference::reference_albedo(rays, resolve_camera(scene, s), s.width, s.height, {8, 1}, pool);
    const auto error = [&](TextureFilter filter, int anisotropy) {
        RenderSettings r = s;
        r.texture_filter = filter, r.anisotropy = anisotropy;
        r.outputs = {"albedo", "position"};
        const FrameResult f = render_frame(scene, r, pool);
        double sum = 0.0;
        std::size_t n = 0;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) {
                if (f.buffers.position->at(x, y).w == 0.0f) continue;
                const glm::u8vec4 a = f.buffers.albedo->at(x, y);
                for (int c = 0; c < 3; ++c) {
                    const double d = srgb8_to_linear_table()[a[c]] - truth.at(x, y)[c];
                    sum += d * d;
                }
                ++n;
            }
        EXPECT_GT(n, static_cast<std::size_t>(s.width * s.height / 2));
        return std::sqrt(sum / static_cast<double>(3 * n));
    };
    const double nearest = error(TextureFilter::Nearest, 1), bilinear = error(TextureFilter::Bilinear, 1),
                 trilinear = error(TextureFilter::Trilinear, 1), aniso = error(TextureFilter::Trilinear, 16);
    EXPECT_LT(trilinear, 0.7 * bilinear) << "nearest " << nearest << ", bilinear " << bilinear;
    EXPECT_LT(bilinear, nearest);
    EXPECT_LT(aniso, 0.9 * trilinear) << "trilinear " << trilinear << ", anisotropic 16x " << aniso;
    EXPECT_EQ(error(TextureFilter::Sampler, 1), trilinear);  // the plane's sampler is glTF's default: trilinear
}

}  // namespace
}  // namespace tessera
