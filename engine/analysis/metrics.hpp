#pragma once
// Error metrics of an approximation against a reference image, over a mask of pixels:
// the numbers behind docs/error-vs-runtime.md.
#include <cstddef>
#include <cstdint>

#include "core/image.hpp"

namespace tessera::analysis {

using Mask = Image<std::uint8_t>;  // 1 = the pixel counts

struct ErrorMetrics {
    std::size_t pixels = 0;
    double rmse = 0.0;
    double mae = 0.0;
    double bias = 0.0;        // mean of (approximation - reference): > 0 = too bright / too open
    double ssim = 1.0;        // mean structural similarity over the mask (Wang et al. 2004)
    double psnr = 0.0;        // 10 log10(1 / MSE), peak 1; infinite for identical images
    double over_threshold = 0.0;  // fraction of pixels with |error| > threshold
};

// Scalar images in [0, 1] (AO). `threshold` is the |error| counted by over_threshold.
ErrorMetrics compare(const ImageR32F& approximation, const ImageR32F& reference, const Mask& mask,
                     double threshold = 0.1);
// RGB images in [0, 1] (display values): errors over all three channels, SSIM on luminance.
ErrorMetrics compare(const ImageRGB32F& approximation, const ImageRGB32F& reference, const Mask& mask,
                     double threshold = 0.1);

// SSIM per pixel: 11x11 Gaussian window, sigma 1.5, K1 = 0.01, K2 = 0.03, L = 1, as in
// Wang, Bovik, Sheikh, Simoncelli 2004, "Image Quality Assessment: From Error Visibility to
// Structural Similarity"; the window is clamped at the borders.
ImageR32F ssim_map(const ImageR32F& a, const ImageR32F& b);

// Covered pixels of a G-buffer position image (w != 0).
Mask coverage_mask(const ImageRGBA32F& view_position);
// Covered pixels next to a depth discontinuity: a 4-neighbour that is background or whose
// view-space depth differs by more than `relative` of this pixel's. SSAO's worst errors
// (halos, leaks across silhouettes) live here.
Mask depth_edge_mask(const ImageRGBA32F& view_position, float relative = 0.05f);

}  // namespace tessera::analysis
