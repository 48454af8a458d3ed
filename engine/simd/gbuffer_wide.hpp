#pragma once
// The vectorised shading phase of the G-buffer (shaders_cpp/gbuffer.cpp's gbuffer_fragment),
// for one run of pixels that one triangle owns, W pixels at a time (16 on AVX-512, 8 on AVX2,
// 4 on SSE2). It covers draws without textures, whose albedo and emissive are the material's
// constants; the pass writes those itself, so this interpolates and writes the two varying
// targets: the view-space position and the renormalised, possibly flipped, normal.
//
// Each lane repeats the shader's arithmetic in its order: the rasterizer's interpolation
// (w0 c0 + w1 c1) + w2 c2, glm::length = sqrt((x x + y y) + z z), the division n / len, the
// fallback normal and the double-sided flip. So it writes the scalar shader's bits, and the
// pass compares a grid of pixels with the shader every frame (pipeline/passes/gbuffer_pass).
#include "simd/isa.hpp"

namespace tessera::simd {

struct GBufferWideRow {
    const float* w[3] = {};          // count perspective-correct weights each
    const float* corners = nullptr;  // the triangle's corner varyings: 3 x stride floats
    int stride = 0;                  // varyings per corner
    int position = -1, normal = -1;  // their slots in a corner; -1 where the target is not written
    bool flip_normal = false;        // a double-sided material seen from behind
    int count = 0;
    float* position_out = nullptr;   // rgba32f texels from the run's first pixel
    float* normal_out = nullptr;     // rgb32f texels
};

void gbuffer_wide_row(Isa isa, const GBufferWideRow& row);

}  // namespace tessera::simd
