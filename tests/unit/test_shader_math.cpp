// The shader library's transcendental functions (shaders_cpp/lib/math.hpp) against double
// precision, and each lane width against the scalar instantiation bit for bit, including the
// special values (0, denormals, negatives, infinities, NaN).
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "shaders_cpp/lib/math.hpp"

namespace tessera {
namespace {

using shaders::exp2;
using shaders::log2;

double rel_error(double got, double want) { return std::fabs(got - want) / std::max(std::fabs(want), 1e-300); }

TEST(ShaderMath, Exp2WithinTwoUlp) {
    double worst = 0.0;
    for (float x = -125.0f; x < 127.0f; x += 0.001953125f * 3.1f) worst = std::max(worst, rel_error(exp2(x), std::exp2(static_cast<double>(x))));
    EXPECT_LT(worst, 2.5e-7) << "about 2 ulp";
    EXPECT_EQ(exp2(0.0f), 1.0f);
    EXPECT_EQ(exp2(-200.0f), 0.0f);
    EXPECT_EQ(exp2(200.0f), std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(exp2(std::numeric_limits<float>::quiet_NaN())));
}

TEST(ShaderMath, Log2WithinTwoUlpOfItsArgument) {
    Pcg32 rng(5);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        const float x = std::ldexp(0.5f + rng.next_float(), static_cast<int>(rng.next_u32() % 250) - 125);
        worst = std::max(worst, std::fabs(log2(x) - std::log2(static_cast<double>(x))));
    }
    EXPECT_LT(worst, 1e-5) << "absolute, for results up to 126";
    EXPECT_EQ(log2(1.0f), 0.0f);
    EXPECT_EQ(log2(0.0f), -std::numeric_limits<float>::infinity());
    EXPECT_TRUE(std::isnan(log2(-1.0f)));
    EXPECT_EQ(log2(std::numeric_limits<float>::infinity()), std::numeric_limits<float>::infinity());
}

TEST(ShaderMath, PowForSpecularLobesAndTheSrgbCurve) {
    double worst = 0.0;
    for (float x = 0.0005f; x <= 1.0f; x += 0.00037f)
        for (float y : {1.0f / 2.4f, 2.4f, 8.0f, 32.0f, 128.0f}) {
            const double want = std::pow(static_cast<double>(x), static_cast<double>(y));
            if (want < 1e-30) continue;
            worst = std::max(worst, rel_error(shaders::pow(x, y), want) / std::max(1.0, std::fabs(y * std::log2(x)) / 8.0));
        }
    EXPECT_LT(worst, 2e-6);
    EXPECT_EQ(shaders::pow(0.0f, 32.0f), 0.0f);
    EXPECT_EQ(shaders::pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(shaders::pow(0.7f, 0.0f), 1.0f);
}

TEST(ShaderMath, TrigonometryForGtao) {
    double worst_sin = 0.0, worst_cos = 0.0, worst_atan = 0.0, worst_acos = 0.0;
    for (float x = -20.0f; x < 20.0f; x += 0.0123f) {
        worst_sin = std::max(worst_sin, std::fabs(shaders::sin(x) - std::sin(static_cast<double>(x))));
        worst_cos = std::max(worst_cos, std::fabs(shaders::cos(x) - std::cos(static_cast<double>(x))));
    }
    for (float y = -3.0f; y <= 3.0f; y += 0.0371f)
        for (float x = -3.0f; x <= 3.0f; x += 0.0413f)
            worst_atan = std::max(worst_atan, std::fabs(shaders::atan2(y, x) - std::atan2(static_cast<double>(y), static_cast<double>(x))));
    for (float x = -1.0f; x <= 1.0f; x += 0.00097f) worst_acos = std::max(worst_acos, std::fabs(shaders::acos(x) - std::acos(static_cast<double>(x))));
    EXPECT_LT(worst_sin, 5e-7);
    EXPECT_LT(worst_cos, 5e-7);
    EXPECT_LT(worst_atan, 5e-7);
    EXPECT_LT(worst_acos, 1e-6);
    EXPECT_EQ(shaders::atan2(0.0f, 0.0f), 0.0f);
    EXPECT_NEAR(shaders::acos(1.0f), 0.0f, 1e-7f);
    EXPECT_NEAR(shaders::acos(-1.0f), 3.14159265f, 1e-6f);
}

// The same bits from one pixel and from every lane width (where this CPU runs it).
template <int W>
void expect_lanes_equal_scalar(const std::vector<float>& xs) {
    using F = simd::F<W>;
    for (std::size_t i = 0; i + W <= xs.size(); i += W) {
        F x{};
        for (int l = 0; l < W; ++l) x[l] = xs[i + static_cast<std::size_t>(l)];
        const F e = shaders::exp2(x), g = shaders::log2(x), p = shaders::pow(x, F{} + 2.4f), s = shaders::linear_to_srgb(x);
        for (int l = 0; l < W; ++l) {
            const float v = x[l];
            const float want[4] = {shaders::exp2(v), shaders::log2(v), shaders::pow(v, 2.4f), shaders::linear_to_srgb(v)};
            const float got[4] = {e[l], g[l], p[l], s[l]};
            for (int k = 0; k < 4; ++k) ASSERT_EQ(std::memcmp(&want[k], &got[k], sizeof(float)), 0) << "function " << k << " at " << v;
        }
    }
}

TEST(ShaderMath, LanesGiveTheScalarBits) {
    std::vector<float> xs = {0.0f, -0.0f, 1e-40f, -1.0f, 1.0f, 0.5f, 2.0f, 100.0f, 127.9f, -126.5f, -200.0f, 300.0f,
                             std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN(), 0.0031308f};
    Pcg32 rng(9);
    for (int i = 0; i < 4096; ++i) xs.push_back((rng.next_float() - 0.3f) * 40.0f);
    // 4 lanes: the base instruction set's. The 8 and 16 lane instantiations exist only inside
    // the AVX2 and AVX-512 shader objects; the shaders' own lane tests (test_*_wide.cpp) cover
    // them there, the composite's over every sRGB step and the special values.
    expect_lanes_equal_scalar<4>(xs);
}

}  // namespace
}  // namespace tessera
