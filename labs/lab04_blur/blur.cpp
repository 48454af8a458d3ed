// Lab 4: blurring the AO. Edit this file only; see README.md in this folder.
#include "shaders_cpp/blur.hpp"

#include <cmath>

namespace tessera::shaders {

float blur_box4(int x, int y, const ImageR32F& ao) {
    // TODO 1: the mean of the 16 texels at offsets -2..1 in x and in y around (x, y), read with
    // ao.clamped(...) so the borders repeat the edge texel (GL_CLAMP_TO_EDGE).
    return ao.at(x, y);
}

float blur_bilateral4(int x, int y, const ImageR32F& ao, const ImageRGBA32F& position, float sigma) {
    // TODO 2: the same 16 taps, each weighted by w = exp(-(dz / sigma)^2 / 2), where dz is the
    // difference between the tap's view-space z and this pixel's (position.clamped(...).z).
    // Background taps (w == 0 in position) weigh 0; a background pixel keeps its own value.
    // Return the weighted mean.
    (void)position, (void)sigma;
    return ao.at(x, y);
}

}  // namespace tessera::shaders
