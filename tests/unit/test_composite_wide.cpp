// The vectorised composite (engine/simd/) against the shader it copies
// (shaders_cpp/composite.cpp): the same 8-bit pixel for HDR values across the whole range,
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
#include "simd/composite_wide.hpp"

namespace tessera {
namespace {

// HDR values whose tone-mapped value lands on and around each sRGB code's threshold.
std::vector<float> interesting_values() {
    std::vector<float> v = {0.0f, -0.0f, -1.0f, 1e-40f, 1e-30f, 1e-3f, 0.5f, 1.0f, 2.0f, 100.0f, 65504.0f, 1e30f,
                            std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::max()};
    const Srgb8Tables t = srgb8_tables();
    for (int k = 0; k < 255; ++k) {
        // Invert the ACES fit approximately by bisection, then take neighbours.
        float lo = 0.0f, hi = 100.0f;
        for (int i = 0; i < 60; ++i) {
            const float mid = 0.5f * (lo + hi);
            (shaders::tone_map_aces(glm::vec3(mid)).x < t.threshold[k] ? lo : hi) = mid;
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
    const Srgb8Tables t = srgb8_tables();
    for (simd::Isa isa : simd::available_isas())
        for (float exposure : {1.0f, 0.37f, 4.0f}) {
            SCOPED_TRACE(simd::isa_name(isa) + " exposure " + std::to_string(exposure));
            ImageRGBA8 out(w, h, glm::u8vec4(1, 2, 3, 4));
            simd::CompositeWideFrame f;
            f.hdr = &hdr.data()->x;
            f.width = w;
            f.height = h;
            f.exposure = exposure;
            f.srgb_threshold = t.threshold;
            f.srgb_bucket_code = t.bucket_code;
            f.srgb_first_bucket = t.first_bucket;
            f.srgb_shift = t.shift;
            f.out = &out.data()->x;
            simd::composite_wide_rows(isa, f, 0, h / 3);
            simd::composite_wide_rows(isa, f, h / 3, h);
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

}  // namespace
}  // namespace tessera
