#pragma once
// The body of the vectorised box blur, included by each kernels_<isa>.cpp with a lane count W.
// Where fewer than W pixels remain in a row, the last W of the interior are recomputed (the
// same values), so no lane reads past the row.
#include <cstring>

#include "simd/blur_wide.hpp"
#include "simd/lanes.hpp"

namespace tessera::simd {
namespace {

template <int W>
inline F<W> load(const float* p) {
    F<W> v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

template <int W>
inline void box_blur4_at(const float* ao, int width, float* out, int x, int y) {
    F<W> sum = splat<W>(0.0f);
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) sum += load<W>(ao + static_cast<std::ptrdiff_t>(y + dy) * width + x + dx);
    const F<W> mean = sum / 16.0f;
    std::memcpy(out + static_cast<std::ptrdiff_t>(y) * width + x, &mean, sizeof mean);
}

template <int W>
void box_blur4_rows(const float* ao, int width, int height, float* out, int row_begin, int row_end) {
    const int x_begin = 2, x_end = width - 1;
    if (x_end - x_begin < W) {  // too narrow for one vector: one lane at a time
        for (int y = row_begin; y < row_end; ++y)
            for (int x = x_begin; x < x_end; ++x) {
                float sum = 0.0f;
                for (int dy = -2; dy < 2; ++dy)
                    for (int dx = -2; dx < 2; ++dx) sum += ao[static_cast<std::ptrdiff_t>(y + dy) * width + x + dx];
                out[static_cast<std::ptrdiff_t>(y) * width + x] = sum / 16.0f;
            }
        return;
    }
    (void)height;
    for (int y = row_begin; y < row_end; ++y) {
        for (int x = x_begin; x + W <= x_end; x += W) box_blur4_at<W>(ao, width, out, x, y);
        box_blur4_at<W>(ao, width, out, x_end - W, y);
    }
}

}  // namespace
}  // namespace tessera::simd
