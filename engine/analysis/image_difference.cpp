#include "analysis/image_difference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace tessera::analysis {

std::string ImageDifference::summary() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "on %.1f %% of pixels by more than %g (worst %.3g at pixel %d,%d)", 100.0 * fraction(),
                  static_cast<double>(tolerance), static_cast<double>(worst), worst_x, worst_y);
    return buf;
}

ImageDifference image_difference(const FloatImage& got, const FloatImage& want, float tolerance) {
    if (got.width != want.width || got.height != want.height || got.channels != want.channels) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "the image is %dx%d with %d channel(s), the reference %dx%d with %d", got.width, got.height,
                      got.channels, want.width, want.height, want.channels);
        throw InputError(buf);
    }
    ImageDifference d;
    d.width = got.width, d.height = got.height, d.tolerance = tolerance;
    d.per_pixel.resize(static_cast<std::size_t>(got.width) * static_cast<std::size_t>(got.height));
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) {
            float e = 0.0f;
            for (int c = 0; c < got.channels; ++c) {
                const float diff = std::fabs(got.at(x, y, c) - want.at(x, y, c));
                e = std::isnan(diff) ? INFINITY : std::fmax(e, diff);
            }
            d.per_pixel[static_cast<std::size_t>(y) * static_cast<std::size_t>(got.width) + static_cast<std::size_t>(x)] = e;
            if (e > tolerance) ++d.over;
            if (e > d.worst) d.worst = e, d.worst_x = x, d.worst_y = y;
        }
    return d;
}

ImageRGBA8 difference_picture(const ImageDifference& d, bool normalised) {
    ImageRGBA8 out(d.width, d.height, glm::u8vec4(0, 0, 0, 255));
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const float e = d.per_pixel[static_cast<std::size_t>(y) * static_cast<std::size_t>(d.width) + static_cast<std::size_t>(x)];
            if (normalised) {
                // An infinite worst (a NaN somewhere) would make every finite difference black.
                const float t = std::isinf(e) ? 1.0f : d.worst > 0.0f && std::isfinite(d.worst) ? e / d.worst : 0.0f;
                const auto g = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(t, 0.0f, 1.0f)));
                out.at(x, y) = {g, g, g, 255};
            } else if (e > d.tolerance) {
                const float t = d.tolerance > 0.0f ? std::fmin(e / (4.0f * d.tolerance), 1.0f) : 1.0f;
                out.at(x, y) = {255, static_cast<std::uint8_t>(255 * (1 - t)), 0, 255};
            } else {
                out.at(x, y) = {static_cast<std::uint8_t>(d.tolerance > 0.0f ? 80 * e / d.tolerance : 0.0f), 0, 0, 255};
            }
        }
    return out;
}

}  // namespace tessera::analysis
