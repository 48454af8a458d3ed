#pragma once
// 8-bit pictures of float buffers, for looking at (the EXR files hold the data).
#include "core/image.hpp"

namespace tessera::io {

ImageRGBA8 view_normal(const ImageRGB32F& normal, const ImageRGBA32F* position);  // n * 0.5 + 0.5
ImageRGBA8 view_position(const ImageRGBA32F& position);  // xyz mapped over the covered range
ImageRGBA8 view_depth(const ImageR32F& depth, float background);  // stretched over the covered range
ImageRGBA8 view_scalar(const ImageR32F& value);          // [0, 1] as grey
ImageRGBA8 view_linear(const ImageRGB32F& radiance);     // clamp, sRGB-encode (no tone map)
// Linear radiance through the composite stage (exposure, ACES, sRGB), as `final` is made.
ImageRGBA8 tone_mapped(const ImageRGB32F& radiance, float exposure);

}  // namespace tessera::io
