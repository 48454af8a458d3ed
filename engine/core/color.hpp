#pragma once
// sRGB transfer functions (IEC 61966-2-1), used for textures (glTF baseColorTexture is
// sRGB-encoded), for the albedo G-buffer target (stored 8-bit sRGB like GL_SRGB8_ALPHA8)
// and for the composite's output encoding.
#include <cstdint>

#include "shaders_cpp/lib/math.hpp"

namespace tessera {

// The curves themselves are written once, in the shader library (shaders_cpp/lib/math.hpp),
// over the lane type: these are their one-pixel instantiations.
inline float srgb_to_linear(float c) { return shaders::srgb_to_linear(c); }
inline float linear_to_srgb(float c) { return shaders::linear_to_srgb(c); }

// Quantise [0, 1] to 8 bits with round-to-nearest; NaN and out-of-range values clamp.
inline std::uint8_t unorm8(float v) { return static_cast<std::uint8_t>(shaders::unorm8(v)); }

// Decoding table for 8-bit sRGB texels.
const float* srgb8_to_linear_table();

}  // namespace tessera
