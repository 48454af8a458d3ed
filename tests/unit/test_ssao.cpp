// SSAO's CPU side (kernel, noise, random numbers) and the shader's building blocks.
#include <cmath>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "shaders_cpp/blur.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera {
namespace {

TEST(Pcg32, MatchesTheReferenceImplementation) {
    // pcg32-demo from pcg-c-basic: pcg32_srandom_r(&rng, 42u, 54u), first six outputs.
    Pcg32 rng(42u, 54u);
    const std::uint32_t expected[] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
    for (std::uint32_t e : expected) EXPECT_EQ(rng.next_u32(), e);
}

TEST(Pcg32, FloatsAreInTheUnitInterval) {
    Pcg32 rng(3);
    for (int i = 0; i < 10000; ++i) {
        const float f = rng.next_float();
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
    }
}

class KernelTest : public testing::TestWithParam<int> {};

TEST_P(KernelTest, EverySampleIsInTheUnitHemisphere) {
    for (auto shape : {shaders::KernelShape::Biased, shaders::KernelShape::Unbiased}) {
        const auto k = shaders::make_ssao_kernel(GetParam(), shape, 1);
        ASSERT_EQ(k.size(), static_cast<std::size_t>(GetParam()));
        for (std::size_t i = 0; i < k.size(); ++i) {
            EXPECT_GE(k[i].z, 0.0f) << "sample " << i << " is below the surface";
            EXPECT_LE(glm::length(k[i]), 1.0f + 1e-6f) << "sample " << i << " is outside the unit hemisphere";
        }
    }
}

TEST_P(KernelTest, CentreBiasScalesSampleIByLerpOfISquared) {
    const int n = GetParam();
    const auto biased = shaders::make_ssao_kernel(n, shaders::KernelShape::Biased, 5);
    const auto uniform = shaders::make_ssao_kernel(n, shaders::KernelShape::Unbiased, 5);
    for (int i = 0; i < n; ++i) {
        const float t = static_cast<float>(i) / n;
        const float scale = 0.1f + 0.9f * t * t;
        const auto& b = biased[static_cast<std::size_t>(i)];
        const auto& u = uniform[static_cast<std::size_t>(i)];
        EXPECT_NEAR(b.x, u.x * scale, 1e-6f);
        EXPECT_NEAR(b.y, u.y * scale, 1e-6f);
        EXPECT_NEAR(b.z, u.z * scale, 1e-6f);
        EXPECT_LE(glm::length(b), scale + 1e-6f);
    }
}

INSTANTIATE_TEST_SUITE_P(SampleCounts, KernelTest, testing::Values(1, 4, 16, 64, 256));

TEST(SsaoKernel, SameSeedSameKernelOtherSeedOtherKernel) {
    EXPECT_EQ(shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 9),
              shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 9));
    EXPECT_NE(shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 9),
              shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 10));
}

TEST(SsaoNoise, RotationVectorsLieInTheTangentPlane) {
    const auto noise = shaders::make_ssao_noise(16, 1);
    bool all_same = true;
    for (const auto& v : noise) {
        EXPECT_EQ(v.z, 0.0f);
        EXPECT_LE(std::fabs(v.x), 1.0f);
        EXPECT_LE(std::fabs(v.y), 1.0f);
        all_same = all_same && v == noise[0];
    }
    EXPECT_FALSE(all_same);
}

void expect_orthonormal(const glm::mat3& m, const glm::vec3& normal) {
    for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(m[i][c]));
        EXPECT_NEAR(glm::length(m[i]), 1.0f, 1e-4f);
        for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(m[i], m[j]), 0.0f, 1e-4f);
    }
    EXPECT_NEAR(glm::distance(m[2], normal), 0.0f, 1e-6f) << "the TBN's third column is the normal";
    EXPECT_NEAR(glm::determinant(m), 1.0f, 1e-4f) << "right-handed";
}

TEST(SsaoTbn, OrthonormalForRandomNormalsAndNoise) {
    Pcg32 rng(11);
    for (int i = 0; i < 2000; ++i) {
        glm::vec3 n(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, rng.next_float() * 2 - 1);
        if (glm::length(n) < 1e-3f) continue;
        n = glm::normalize(n);
        const glm::vec3 noise(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, 0.0f);
        expect_orthonormal(shaders::ssao_tbn(n, noise), n);
    }
}

TEST(SsaoTbn, DegenerateNoiseParallelToTheNormalOrZero) {
    for (const glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::normalize(glm::vec3(1, 1, 0))}) {
        expect_orthonormal(shaders::ssao_tbn(n, n), n);
        expect_orthonormal(shaders::ssao_tbn(n, -n * 0.5f), n);
        expect_orthonormal(shaders::ssao_tbn(n, glm::vec3(0.0f)), n);
        expect_orthonormal(shaders::ssao_tbn(n, n + glm::vec3(1e-7f, 0, 0)), n);
    }
}

// A G-buffer of a flat floor seen from above at height 1: nothing occludes it.
struct FlatScene {
    ImageRGBA32F position{32, 32};
    ImageRGB32F normal{32, 32};
    std::vector<glm::vec3> kernel = shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 1);
    shaders::NoiseTexture noise = shaders::make_ssao_noise(16, 1);
    shaders::SsaoUniforms u;
    FlatScene() {
        u.kernel = &kernel;
        u.noise = &noise;
        u.projection = glm::mat4(1.0f);
        u.projection[2][3] = -1.0f;  // w = -z: a simple perspective, fov 90 degrees
        u.projection[3][3] = 0.0f;
        u.radius = 0.5f;  // 8 pixels at this distance
        u.bias = 0.001f;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const float ndc_x = (x + 0.5f) / 16 - 1, ndc_y = 1 - (y + 0.5f) / 16;
                position.at(x, y) = glm::vec4(ndc_x, ndc_y, -1.0f, 1.0f);  // the plane z = -1
                normal.at(x, y) = glm::vec3(0, 0, 1);
            }
    }
};

TEST(SsaoShader, OpenPlaneIsUnoccludedAndAStepOccludes) {
    FlatScene s;
    ImageR32F depth = shaders::view_depth_of(s.position);
    const shaders::SsaoInputs in{s.position, s.normal, depth};
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) EXPECT_FLOAT_EQ(shaders::ssao_at(x, y, in, s.u), 1.0f);
    // Raise the right half by 0.1 toward the camera: pixels just left of the step see it.
    for (int y = 0; y < 32; ++y)
        for (int x = 16; x < 32; ++x) s.position.at(x, y).z = -0.9f;
    depth = shaders::view_depth_of(s.position);
    const float near_step = shaders::ssao_at(15, 16, in, s.u);
    const float far_from_step = shaders::ssao_at(2, 16, in, s.u);
    EXPECT_LT(near_step, 0.95f);
    EXPECT_FLOAT_EQ(far_from_step, 1.0f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const float ao = shaders::ssao_at(x, y, in, s.u);
            EXPECT_GE(ao, 0.0f);
            EXPECT_LE(ao, 1.0f);
        }
}

TEST(SsaoShader, BackgroundPixelsAreUnoccluded) {
    FlatScene s;
    s.position.at(3, 3).w = 0.0f;
    const ImageR32F depth = shaders::view_depth_of(s.position);
    EXPECT_EQ(shaders::ssao_at(3, 3, {s.position, s.normal, depth}, s.u), 1.0f);
}

TEST(Blur, BoxOfSixteenWithClampedBorders) {
    ImageR32F ao(8, 8, 1.0f);
    ao.at(0, 0) = 0.0f;
    // At (0,0) the taps x,y in {-2..1} clamp to {0,0,0,1}: texel (0,0) is read 3 x 3 = 9 times.
    EXPECT_FLOAT_EQ(shaders::blur_box4(0, 0, ao), 1.0f - 9.0f / 16.0f);
    // At (2,2) the window is x,y in {0..3}: (0,0) once.
    EXPECT_FLOAT_EQ(shaders::blur_box4(2, 2, ao), 15.0f / 16.0f);
    // At (3,3) the window starts at 1: (0,0) is outside it (the half-texel shift up-left).
    EXPECT_FLOAT_EQ(shaders::blur_box4(3, 3, ao), 1.0f);
}

}  // namespace
}  // namespace tessera
