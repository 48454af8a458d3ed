// The composite shader's lane instantiations (shaders_cpp/composite.cpp) against its scalar
// instantiation: the same 8-bit pixel for HDR values across the whole range,
// the special values (NaN, infinities, negatives, zero, denormals) and values at every step
// of the 8-bit sRGB encoding, on every instruction set this CPU has.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/color.hpp"
#include "core/image.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/composite.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

// HDR values whose tone-mapped value lands on and around each sRGB code's threshold.
std::vector<float> interesting_values() {
    std::vector<float> v = {0.0f, -0.0f, -1.0f, 1e-40f, 1e-30f, 1e-3f, 0.5f, 1.0f, 2.0f, 100.0f, 65504.0f, 1e30f,
                            std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::max()};
    for (int k = 0; k < 255; ++k) {
        // Invert the ACES fit and the encoding approximately by bisection, then take neighbours.
        float lo = 0.0f, hi = 100.0f;
        for (int i = 0; i < 60; ++i) {
            const float mid = 0.5f * (lo + hi);
            (shaders::composite_fragment(glm::vec3(mid), {1.0f}).r <= k ? lo : hi) = mid;
        }
        for (float x = std::nextafter(lo, 0.0f), n = 0; n < 4; x = std::nextafter(x, 1e9f), ++n) v.push_back(x);
    }
    Pcg32 rng(11);
    for (int i = 0; i < 4000; ++i) v.push_back(std::ldexp(rng.next_float(), static_cast<int>(rng.next_u32() % 40) - 30));
    return v;
}

TEST(CompositeWide, EqualsTheScalarShaderBitForBit) {
    const std::vector<float> values = interesting_values();
    const int w = 37, h = static_cast<int>((values.size() + w - 1) / w);
    ImageRGB32F hdr(w, h);
    for (int i = 0; i < w * h; ++i) {
        const auto at = [&](int k) { return values[static_cast<std::size_t>(k) % values.size()]; };
        hdr.data()[i] = glm::vec3(at(i), at(i * 7 + 1), at(i * 13 + 2));
    }
    for (simd::Isa isa : simd::available_isas())
        for (float exposure : {1.0f, 0.37f, 4.0f}) {
            SCOPED_TRACE(simd::isa_name(isa) + " exposure " + std::to_string(exposure));
            ImageRGBA8 out(w, h, glm::u8vec4(1, 2, 3, 4));
            simd::with_lane_type(isa, [&]<class Float>() {
                shaders::composite_block<Float>({0, w, 0, h / 3, 1}, hdr, {exposure}, out);
                shaders::composite_block<Float>({0, w, h / 3, h, 1}, hdr, {exposure}, out);
            });
            int differing = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const glm::u8vec4 scalar = shaders::composite_fragment(hdr.at(x, y), {exposure});
                    if (scalar != out.at(x, y) && ++differing <= 5)
                        ADD_FAILURE() << "pixel (" << x << ", " << y << ") hdr " << hdr.at(x, y).x << ": scalar " << int(scalar.r)
                                      << ", vectorised " << int(out.at(x, y).r);
                }
            EXPECT_EQ(differing, 0);
        }
}

// The composite encodes with the sRGB formula itself (no table), as the G-buffer's albedo does.
TEST(CompositeShader, EncodesWithTheSrgbFormula) {
    // Against the standard's curve in double precision: within half a code everywhere.
    for (int i = 0; i <= 1000; ++i) {
        const double c = i / 1000.0;
        const double exact = (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055) * 255.0;
        EXPECT_NEAR(static_cast<double>(shaders::linear_to_srgb(static_cast<float>(c))) * 255.0, exact, 1e-3) << c;
    }
}

}  // namespace
}  // namespace tessera
