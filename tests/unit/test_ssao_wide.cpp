// The SSAO shader's lane instantiations (shaders_cpp/ssao.cpp on 4, 8 or 16 pixels at once)
// against its scalar instantiation: the same value, bit for bit, for every pixel, on every
// instruction set this CPU has, including the cases where lanes take different sides of a
// mask (background, samples behind the camera or off the screen, a normal parallel to the
// noise, NaN normals, huge coordinates) and row tails shorter than the lane count. One source
// makes that true by construction; this test catches a broken load, store or dispatch.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"
#include "shaders_cpp/gtao.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_raymarch.hpp"
#include "shaders_cpp/ssao_upsample.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

struct Case {
    const char* name;
    int width, height, samples, step;
    float center_offset;
    bool constant_noise;
};

// A wavy surface in front of a perspective camera, with holes, and a pixel of each edge case.
struct GBuffer {
    ImageRGBA32F position;
    ImageRGB32F normal;
    GBuffer(int w, int h, std::uint64_t seed) : position(w, h), normal(w, h) {
        Pcg32 rng(seed);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float u = (x + 0.5f) / w * 2 - 1, v = 1 - (y + 0.5f) / h * 2;
                const float z = -1.5f - 0.4f * std::sin(7 * u) * std::cos(5 * v) - 0.3f * rng.next_float();
                const bool hole = rng.next_float() < 0.08f;
                position.at(x, y) = hole ? glm::vec4(0.0f) : glm::vec4(u * -z, v * -z * 0.75f, z, 1.0f);
                normal.at(x, y) = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, 1.0f));
            }
        auto put = [&](int x, int y, glm::vec4 p, glm::vec3 n) {
            if (x < w && y < h) position.at(x, y) = p, normal.at(x, y) = n;
        };
        const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
        put(1, 1, {0.0f, 0.0f, -0.05f, 1.0f}, {0, 0, 1});               // samples behind the camera
        put(2, 1, {1e30f, -1e30f, -1e30f, 1.0f}, {0, 0, 1});            // projections overflow
        put(3, 1, {0.1f, 0.1f, -1.0f, 1.0f}, {0, 0, -1});               // the other branch of the fallback basis
        put(4, 1, {0.1f, 0.1f, -1.0f, 1.0f}, {nan, nan, nan});          // a NaN normal
        put(5, 1, {0.1f, 0.1f, -1.0f, 1.0f}, {0, 0, 0});                // a zero normal
        put(6, 1, {0.1f, 0.1f, -1.0f, 1.0f}, {1, 0, 0});                // parallel to a noise vector
        put(7, 1, {-3.0f, 2.0f, -1.0f, 1.0f}, {0, 0, 1});               // far off the screen
        put(8, 1, {0.1f, 0.1f, -inf, 1.0f}, {0, 0, 1});                 // infinitely far
        put(9, 1, {0.0f, 0.0f, -1.0f, 0.0f}, {0, 0, 1});                // background
    }
};

void expect_same_as_scalar(const Case& c, simd::Isa isa) {
    SCOPED_TRACE(std::string(c.name) + " on " + simd::isa_name(isa));
    const GBuffer g(c.width, c.height, 7);
    const auto kernel = shaders::make_ssao_kernel(c.samples, shaders::KernelShape::Biased, 3);
    const shaders::NoiseTexture noise = c.constant_noise ? shaders::make_constant_noise() : shaders::make_ssao_noise(c.samples, 3);
    // The parallel-to-noise pixel needs a noise vector exactly along x.
    shaders::NoiseTexture noise_x = noise;
    noise_x[1] = glm::vec3(1, 0, 0);
    shaders::SsaoUniforms u;
    u.kernel = &kernel;
    u.noise = &noise_x;
    u.projection = glm::perspective(glm::radians(60.0f), static_cast<float>(c.width) / c.height, 0.1f, 100.0f);
    u.radius = 0.3f;
    u.bias = 0.0025f;
    u.center_offset = c.center_offset;

    const ImageR32F view_depth = shaders::view_depth_of(g.position);
    const shaders::SsaoInputs in{g.position, g.normal, view_depth};
    ImageR32F out((c.width + c.step - 1) / c.step, (c.height + c.step - 1) / c.step, -7.0f);
    // In four blocks, so ranges that start past 0 and end short of the image are covered too.
    const int mi = out.width() / 3, mj = out.height() / 2;
    simd::with_lane_type(isa, [&]<class Float>() {
        for (const shaders::Block& b : {shaders::Block{0, mi, 0, mj, c.step}, shaders::Block{mi, out.width(), 0, mj, c.step},
                                        shaders::Block{0, mi, mj, out.height(), c.step},
                                        shaders::Block{mi, out.width(), mj, out.height(), c.step}})
            shaders::ssao_block<Float>(b, in, u, out, nullptr);
    });

    int differing = 0, occluded = 0;
    for (int j = 0; j < out.height(); ++j)
        for (int i = 0; i < out.width(); ++i) {
            const float scalar = shaders::ssao_at(i, j, in, u, c.step);
            const float wide = out.at(i, j);
            occluded += scalar < 1.0f;
            if (std::memcmp(&scalar, &wide, sizeof(float)) != 0 && ++differing <= 5)
                ADD_FAILURE() << "pixel (" << i * c.step << ", " << j * c.step << "): scalar " << scalar << ", vectorised " << wide;
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(occluded, out.width() * out.height() / 10) << "the scene should be occluded in places, or it tests little";
}

// GTAO's lanes against its scalar instantiation, on the same G-buffers (walks that leave the
// screen at different steps in different lanes, background taps, half resolution).
void expect_gtao_same_as_scalar(const Case& c, simd::Isa isa) {
    SCOPED_TRACE(std::string(c.name) + " GTAO on " + simd::isa_name(isa));
    const GBuffer g(c.width, c.height, 7);
    const shaders::NoiseTexture noise = c.constant_noise ? shaders::make_constant_noise() : shaders::make_ssao_noise(c.samples, 3);
    shaders::GtaoUniforms u;
    u.noise = &noise;
    u.projection = glm::perspective(glm::radians(60.0f), static_cast<float>(c.width) / c.height, 0.1f, 100.0f);
    u.radius = 0.3f;
    shaders::gtao_budget(c.samples, u.slices, u.steps);
    const shaders::GtaoInputs in{g.position, g.normal};
    ImageR32F out((c.width + c.step - 1) / c.step, (c.height + c.step - 1) / c.step, -7.0f);
    simd::with_lane_type(isa, [&]<class Float>() { shaders::gtao_block<Float>({0, out.width(), 0, out.height(), c.step}, in, u, out); });
    int differing = 0, occluded = 0;
    for (int j = 0; j < out.height(); ++j)
        for (int i = 0; i < out.width(); ++i) {
            const float scalar = shaders::gtao_at(i, j, in, u, c.step);
            occluded += scalar < 1.0f;
            if (std::memcmp(&scalar, &out.at(i, j), sizeof(float)) != 0 && ++differing <= 5)
                ADD_FAILURE() << "pixel (" << i * c.step << ", " << j * c.step << "): scalar " << scalar << ", lanes " << out.at(i, j);
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(occluded, out.width() * out.height() / 10);
}

// The ray march's lanes against its scalar instantiation (rays blocked at different steps in
// different lanes, the early stop once all are, background and off-screen steps).
void expect_raymarch_same_as_scalar(const Case& c, simd::Isa isa) {
    SCOPED_TRACE(std::string(c.name) + " ray march on " + simd::isa_name(isa));
    const GBuffer g(c.width, c.height, 7);
    const shaders::NoiseTexture noise = c.constant_noise ? shaders::make_constant_noise() : shaders::make_ssao_noise(c.samples, 3);
    int rays = 0;
    shaders::RayMarchUniforms u;
    shaders::raymarch_budget(c.samples, rays, u.steps);
    const std::vector<glm::vec3> directions = shaders::make_raymarch_directions(rays);
    const shaders::RotationTexture rotations = shaders::make_raymarch_rotations(noise);
    u.directions = &directions;
    u.rotations = &rotations;
    u.projection = glm::perspective(glm::radians(60.0f), static_cast<float>(c.width) / c.height, 0.1f, 100.0f);
    u.radius = 0.3f;
    u.thickness = 0.3f;
    const ImageR32F view_depth = shaders::view_depth_of(g.position);
    const shaders::SsaoInputs in{g.position, g.normal, view_depth};
    ImageR32F out((c.width + c.step - 1) / c.step, (c.height + c.step - 1) / c.step, -7.0f);
    simd::with_lane_type(isa, [&]<class Float>() { shaders::raymarch_block<Float>({0, out.width(), 0, out.height(), c.step}, in, u, out); });
    int differing = 0, occluded = 0;
    for (int j = 0; j < out.height(); ++j)
        for (int i = 0; i < out.width(); ++i) {
            const float scalar = shaders::raymarch_at(i, j, in, u, c.step);
            occluded += scalar < 1.0f;
            if (std::memcmp(&scalar, &out.at(i, j), sizeof(float)) != 0 && ++differing <= 5)
                ADD_FAILURE() << "pixel (" << i * c.step << ", " << j * c.step << "): scalar " << scalar << ", lanes " << out.at(i, j);
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(occluded, out.width() * out.height() / 20) << "the scene should be occluded in places, or it tests little";
}

class SsaoWide : public testing::TestWithParam<Case> {};

TEST_P(SsaoWide, RayMarchEqualsItsScalarInstantiationBitForBit) {
    for (simd::Isa isa : simd::available_isas()) expect_raymarch_same_as_scalar(GetParam(), isa);
}

TEST_P(SsaoWide, GtaoEqualsItsScalarInstantiationBitForBit) {
    for (simd::Isa isa : simd::available_isas()) expect_gtao_same_as_scalar(GetParam(), isa);
}

TEST_P(SsaoWide, EqualsTheScalarShaderBitForBit) {
    for (simd::Isa isa : simd::available_isas()) expect_same_as_scalar(GetParam(), isa);
}

INSTANTIATE_TEST_SUITE_P(Cases, SsaoWide,
                         testing::Values(Case{"full_16", 67, 41, 16, 1, 0.0f, false}, Case{"full_1", 35, 19, 1, 1, 0.0f, false},
                                         Case{"full_64", 50, 30, 64, 1, 0.0f, false},
                                         Case{"tail_only", 3, 12, 16, 1, 0.0f, false},
                                         Case{"half_res", 61, 37, 16, 2, 0.0f, false},
                                         Case{"center_offset", 45, 29, 32, 1, 0.02f, false},
                                         Case{"constant_noise", 40, 25, 16, 1, 0.0f, true}),
                         [](const testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// The half-resolution upsampling's lanes against its scalar instantiation: odd and even
// sizes (the last grid cell alone at an odd edge), holes, and rows whose tails are shorter
// than the lane count.
TEST(SsaoUpsample, LanesEqualTheScalarInstantiationBitForBit) {
    for (const auto& [w, h] : {std::pair{61, 37}, std::pair{64, 30}, std::pair{3, 5}}) {
        const GBuffer g(w, h, 11);
        const ImageR32F view_depth = shaders::view_depth_of(g.position);
        ImageR32F low((w + 1) / 2, (h + 1) / 2);
        Pcg32 rng(5);
        for (int j = 0; j < low.height(); ++j)
            for (int i = 0; i < low.width(); ++i) low.at(i, j) = rng.next_float();
        const shaders::UpsampleInputs in{low, view_depth};
        for (simd::Isa isa : simd::available_isas()) {
            SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " on " + simd::isa_name(isa));
            ImageR32F out(w, h, -7.0f);
            simd::with_lane_type(isa, [&]<class Float>() { shaders::upsample_block<Float>({0, w, 0, h, 1}, in, out); });
            int differing = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const float scalar = shaders::upsample_nearest_depth(x, y, in);
                    if (std::memcmp(&scalar, &out.at(x, y), sizeof(float)) != 0 && ++differing <= 5)
                        ADD_FAILURE() << "pixel (" << x << ", " << y << "): scalar " << scalar << ", lanes " << out.at(x, y);
                }
            EXPECT_EQ(differing, 0);
        }
    }
}

// Nearest depth, not nearest position: across a silhouette a pixel takes the AO of the grid
// cell on its own surface, even where the cell it lies on belongs to the other one.
TEST(SsaoUpsample, TakesTheCellNearestInDepth) {
    // 6x2 pixels: columns 0-2 a near surface (z = -1), 3-5 a far one (z = -5), column 5 of
    // row 0 nothing. The grid (3x1) holds AO 0.1, 0.5 and 0.9 at columns 0, 2 and 4.
    ImageR32F view_depth(6, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 6; ++x) view_depth.at(x, y) = x < 3 ? -1.0f : -5.0f;
    view_depth.at(5, 0) = -std::numeric_limits<float>::infinity();
    ImageR32F low(3, 1);
    low.at(0, 0) = 0.1f, low.at(1, 0) = 0.5f, low.at(2, 0) = 0.9f;
    const shaders::UpsampleInputs in{low, view_depth};
    EXPECT_EQ(shaders::upsample_nearest_depth(0, 0, in), 0.1f);
    EXPECT_EQ(shaders::upsample_nearest_depth(2, 1, in), 0.5f);
    // Pixel 3 lies between cells 1 (column 2, near) and 2 (column 4, far): it is far.
    EXPECT_EQ(shaders::upsample_nearest_depth(3, 0, in), 0.9f);
    EXPECT_EQ(shaders::upsample_nearest_depth(3, 1, in), 0.9f);
    // Pixel 4 is on cell 2 but would look at cell 1 too: its own depth wins.
    EXPECT_EQ(shaders::upsample_nearest_depth(4, 1, in), 0.9f);
    // Where nothing was drawn, nothing is occluded.
    EXPECT_EQ(shaders::upsample_nearest_depth(5, 0, in), 1.0f);
}

TEST(SsaoWidePath, TheBaselineIsAlwaysAvailable) {
    const auto isas = simd::available_isas();
    ASSERT_FALSE(isas.empty());
    EXPECT_EQ(isas.back(), simd::Isa::Sse2x4);
}

// The frame says which SSAO ran, and the two give the same buffer.
TEST(SsaoWidePath, TheFrameReportNamesThePathAndBothPathsAgree) {
    RenderSettings s;
    s.width = 83;
    s.height = 47;
    s.threads = 2;
    s.outputs = {"ssao"};
    const Scene scene = make_cornell_box();
    const FrameResult wide = render_frame(scene, s);
    s.scalar_shaders = true;
    const FrameResult scalar = render_frame(scene, s);
    EXPECT_EQ(wide.report.shader_path("ssao"), simd::isa_name(simd::available_isas().front()));
    EXPECT_EQ(scalar.report.shader_path("ssao"), "scalar");
    EXPECT_TRUE(wide.buffers.ssao_view_z.has_value()) << "the depth buffer the samples read is reported";
    ASSERT_EQ(wide.buffers.ssao->texels().size(), scalar.buffers.ssao->texels().size());
    EXPECT_EQ(std::memcmp(wide.buffers.ssao->data(), scalar.buffers.ssao->data(), wide.buffers.ssao->bytes()), 0);
}

}  // namespace
}  // namespace tessera
