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
    // "Background" says which window that is, and why it cannot be centred). Read the AO
    // with texel_clamped(ao, inv, dx, dy), which repeats the edge texel at the borders
    // (GL_CLAMP_TO_EDGE).
    (void)trace;
    return texel(ao, inv);
}
TESSERA_SCALAR_ONLY(template float blur_box4_fragment<float>(const Invocation<float>&, const ImageR32F&, BlurTrace*);)

template <class Float>
Float blur_bilateral4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, const ImageRGBA32F& position, float sigma,
                               BlurTrace* trace) {
    // TODO 2: a cross-bilateral filter over the same window (Tomasi & Manduchi 1998; README,
    // "Background"): a tap counts less the farther its view-space depth is from this pixel's,
    // by the README's Gaussian weight, `sigma` its width in scene units.
    // Background taps (position's w == 0) do not count at all; a background pixel keeps its own
    // value; the weights are normalised. exp() is given for lanes and for one pixel.
    (void)position, (void)sigma, (void)trace;
    return texel(ao, inv);
}
TESSERA_SCALAR_ONLY(template float blur_bilateral4_fragment<float>(const Invocation<float>&, const ImageR32F&, const ImageRGBA32F&, float,
                                                                   BlurTrace*);)

}  // namespace tessera::shaders

// Given: how the engine runs your blur.
#include "shaders_cpp/blur_entry.inl"
