#pragma once
// The vectorised 4x4 box blur: shaders_cpp/blur.cpp's blur_box4 for W pixels at a time, the
// sixteen taps summed in the shader's order, so it matches the shader bit for bit. Only the
// interior, where no tap is clamped; the blur pass runs the shader itself on the border.
#include "simd/isa.hpp"

namespace tessera::simd {

// For rows [row_begin, row_end) of the interior (2 <= y < height - 1), pixels
// 2 <= x < width - 1: out[y][x] = blur_box4(x, y, ao).
void box_blur4_interior_rows(Isa isa, const float* ao, int width, int height, float* out, int row_begin, int row_end);

}  // namespace tessera::simd
