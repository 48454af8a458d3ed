#pragma once
// The vectorised composite: shaders_cpp/composite.cpp's composite_fragment (exposure, the
// ACES fit, 8-bit sRGB by core/color's tables) for W pixels at a time, bit for bit.
#include <cstdint>

#include "simd/isa.hpp"

namespace tessera::simd {

struct CompositeWideFrame {
    const float* hdr = nullptr;  // RGB32F linear radiance
    int width = 0, height = 0;
    float exposure = 1.0f;
    const float* srgb_threshold = nullptr;        // core/color.hpp's Srgb8Tables
    const std::uint8_t* srgb_bucket_code = nullptr;
    std::uint32_t srgb_first_bucket = 0;
    int srgb_shift = 0;
    std::uint8_t* out = nullptr;  // RGBA8, alpha 255
};

// Rows [row_begin, row_end). Needs width * height * 3 < 2^31.
void composite_wide_rows(Isa isa, const CompositeWideFrame& f, int row_begin, int row_end);

}  // namespace tessera::simd
