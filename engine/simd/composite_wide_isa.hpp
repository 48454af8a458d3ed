#pragma once
// The body of the vectorised composite, included by each kernels_<isa>.cpp with a lane count
// W. It follows composite.cpp (glm::min(a, b) = b < a ? b : a; glm::clamp = min(max(x, lo),
// hi)) and core/color.cpp's linear_to_srgb8.
#include <cstring>

#include "simd/composite_wide.hpp"
#include "simd/lanes.hpp"

namespace tessera::simd {
namespace {

template <int W>
inline F<W> aces(F<W> x) {
    x = select<W>(x > 0.0f, min<W>(x, splat<W>(65504.0f)), splat<W>(0.0f));
    const F<W> mapped = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
    return clamp<W>(mapped, splat<W>(0.0f), splat<W>(1.0f));
}

template <int W>
inline I<W> srgb8(F<W> c, const CompositeWideFrame& f) {
    const I<W> below = ~(c >= f.srgb_threshold[0]);  // NaN too
    const I<W> above = c >= 1.0f;
    const I<W> bucket = (reinterpret_cast<I<W>>(c) >> f.srgb_shift) - static_cast<std::int32_t>(f.srgb_first_bucket);
    I<W> code = gather_bytes<W>(f.srgb_bucket_code, select<W>(below | above, splat_int<W>(0), bucket));
    for (int step = 0; step < 2; ++step) code -= c >= gather<W>(f.srgb_threshold, code);  // true is -1
    return select<W>(below, splat_int<W>(0), select<W>(above, splat_int<W>(255), code));
}

template <int W>
inline void composite_lanes(const CompositeWideFrame& f, int x0, int y) {
    const I<W> x_raw = lane_index<W>() + x0;
    const I<W> inside = x_raw < f.width;
    const I<W> p3 = (select<W>(inside, x_raw, splat_int<W>(f.width - 1)) + y * f.width) * 3;
    const I<W> r = srgb8<W>(aces<W>(gather<W>(f.hdr, p3) * f.exposure), f);
    const I<W> g = srgb8<W>(aces<W>(gather<W>(f.hdr + 1, p3) * f.exposure), f);
    const I<W> b = srgb8<W>(aces<W>(gather<W>(f.hdr + 2, p3) * f.exposure), f);
    const I<W> rgba = r | (g << 8) | (b << 16) | static_cast<std::int32_t>(0xff000000u);
    std::uint8_t* row = f.out + static_cast<std::ptrdiff_t>(y) * f.width * 4;
    for (int lane = 0; lane < W; ++lane)
        if (inside[lane]) {
            const std::int32_t word = rgba[lane];
            std::memcpy(row + 4 * (x0 + lane), &word, sizeof word);
        }
}

template <int W>
void composite_rows(const CompositeWideFrame& f, int row_begin, int row_end) {
    for (int y = row_begin; y < row_end; ++y)
        for (int x0 = 0; x0 < f.width; x0 += W) composite_lanes<W>(f, x0, y);
}

}  // namespace
}  // namespace tessera::simd
