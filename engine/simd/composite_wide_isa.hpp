#pragma once
// The body of the vectorised composite, included by each kernels_<isa>.cpp with a lane count
// W. It follows composite.cpp (glm::min(a, b) = b < a ? b : a; glm::clamp = min(max(x, lo),
// hi)) and core/color.cpp's linear_to_srgb8.
#include <cstring>

#include "simd/composite_wide.hpp"
#include "simd/interleave.hpp"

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
    code -= c >= gather<W>(f.srgb_threshold, code);  // one step up at most (core/color.cpp); true is -1
    return select<W>(below, splat_int<W>(0), select<W>(above, splat_int<W>(255), code));
}

// Every channel goes through the same curve and encoding, so W pixels are three vectors of
// their interleaved RGB floats, loaded as they lie: no gathers, and rows end-to-end (a band of
// rows is one contiguous run of pixels).
template <int W>
void composite_rows(const CompositeWideFrame& f, int row_begin, int row_end) {
    const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(row_end) * f.width;
    for (std::ptrdiff_t p = static_cast<std::ptrdiff_t>(row_begin) * f.width; p < end; p += W) {
        const int n = end - p < W ? static_cast<int>(end - p) : W;
        F<W> rgb[3];
        for (int k = 0; k < 3; ++k) {
            const int floats = 3 * n - k * W;
            rgb[k] = load_first<F<W>>(f.hdr + 3 * p + k * W, floats < 0 ? 0 : (floats > W ? W : floats));
        }
        I<W> code[3];
        for (int k = 0; k < 3; ++k) code[k] = srgb8<W>(aces<W>(rgb[k] * f.exposure), f);
        const I<W> r = deinterleave<W, 3, 0>(code), g = deinterleave<W, 3, 1>(code), b = deinterleave<W, 3, 2>(code);
        const I<W> rgba = r | (g << 8) | (b << 16) | static_cast<std::int32_t>(0xff000000u);
        if (n == W) std::memcpy(f.out + 4 * p, &rgba, sizeof rgba);
        else std::memcpy(f.out + 4 * p, &rgba, 4 * static_cast<std::size_t>(n));  // the last pixels only
    }
}

}  // namespace
}  // namespace tessera::simd
