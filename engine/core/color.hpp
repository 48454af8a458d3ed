#pragma once
// sRGB transfer functions (IEC 61966-2-1), used for textures (glTF baseColorTexture is
// sRGB-encoded), for the albedo G-buffer target (stored 8-bit sRGB like GL_SRGB8_ALPHA8)
// and for the composite's output encoding.
#include <cmath>
#include <cstdint>

namespace tessera {

inline float srgb_to_linear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline float linear_to_srgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

// Quantise [0, 1] to 8 bits with round-to-nearest; NaN and out-of-range values clamp.
inline std::uint8_t unorm8(float v) {
    if (!(v > 0.0f)) return 0;
    if (v >= 1.0f) return 255;
    return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

// Decoding table for 8-bit sRGB texels.
const float* srgb8_to_linear_table();

// unorm8(linear_to_srgb(c)), bit for bit, without the pow: a table lookup among the 255
// linear values where the 8-bit code steps up (found once by bisection over float bit
// patterns, which is exact because the encoding is monotonic). The G-buffer pass encodes
// every fragment's albedo, and the composite every pixel, with it.
std::uint8_t linear_to_srgb8(float c);

// The tables behind linear_to_srgb8, for its vectorised copy (engine/simd/composite_wide):
// code(c) = 0 below threshold[0], 255 from 1 up, else bucket_code[(bits(c) >> shift) -
// first_bucket] plus one for each threshold[code] <= c (at most one). threshold has 256
// entries (the last +infinity); bucket_code has 3 bytes of padding after its last bucket.
struct Srgb8Tables {
    const float* threshold;
    const std::uint8_t* bucket_code;
    std::uint32_t first_bucket;
    int shift;
};
Srgb8Tables srgb8_tables();

}  // namespace tessera
