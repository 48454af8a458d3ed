// Lab 4: blurring the AO. Edit this file only; see README.md in this folder.
//
// `Float` is float for one pixel (what you step through) and a vector of W pixels' values when
// tessera render runs fast: the same code for both. Where one pixel would branch, compute both
// sides and choose per lane with select(mask, a, b).
#include "shaders_cpp/blur.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {

template <class Float>
Float blur_box4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, BlurTrace* trace) {
    // TODO 1: the box filter whose window cancels the 4x4 noise tile exactly (README,
    // "Background"): the mean of the 16 AO texels at offsets -2..1 in x and in y. Read them with
    // texel_clamped(ao, inv, dx, dy), which repeats the edge texel at the borders
    // (GL_CLAMP_TO_EDGE).
    (void)trace;
    return texel(ao, inv);
}
TESSERA_SCALAR_ONLY(template float blur_box4_fragment<float>(const Invocation<float>&, const ImageR32F&, BlurTrace*);)

template <class Float>
Float blur_bilateral4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, const ImageRGBA32F& position, float sigma,
                               BlurTrace* trace) {
    // TODO 2: a cross-bilateral filter over the same 16 taps (Tomasi & Manduchi 1998): each
    // tap's weight is a Gaussian of width `sigma` in the difference between its view-space
    // depth and this pixel's (position's z; exp() is given for lanes and for one pixel).
    // Background taps (position's w == 0) do not count at all; a background pixel keeps its own
    // value. Return the normalised weighted mean.
    (void)position, (void)sigma, (void)trace;
    return texel(ao, inv);
}
TESSERA_SCALAR_ONLY(template float blur_bilateral4_fragment<float>(const Invocation<float>&, const ImageR32F&, const ImageRGBA32F&, float,
                                                                   BlurTrace*);)

}  // namespace tessera::shaders

// Given: how the engine runs your blur.
#include "shaders_cpp/blur_entry.inl"
