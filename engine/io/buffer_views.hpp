#pragma once
// 8-bit pictures of float buffers, for looking at (the EXR files hold the data).
#include "core/image.hpp"

namespace tessera::io {

ImageRGBA8 view_normal(const ImageRGB32F& normal, const ImageRGBA32F* position);  // n * 0.5 + 0.5
ImageRGBA8 view_position(const ImageRGBA32F& position);  // xyz mapped over the covered range
ImageRGBA8 view_depth(const ImageR32F& depth, float background);  // stretched over the covered range
ImageRGBA8 view_scalar(const ImageR32F& value);          // [0, 1] as grey
ImageRGBA8 view_material(const ImageRG32F& material);    // metallic as red, roughness as green
ImageRGBA8 view_linear(const ImageRGB32F& radiance);     // clamp, sRGB-encode (no tone map)
ImageRGBA8 view_display(const ImageRGB32F& display);    // values already display-encoded: clamp to [0, 1]
// |a - b| of display values as a heat map (largest channel x 8): black 0, red 1/8, yellow 1/4,
// white 3/8 or more.
ImageRGBA8 view_error(const ImageRGB32F& a, const ImageRGB32F& b);
// Linear radiance through the composite stage (exposure, ACES, sRGB), as `final` is made.
ImageRGBA8 tone_mapped(const ImageRGB32F& radiance, float exposure);

}  // namespace tessera::io
