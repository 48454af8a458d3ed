#pragma once
// Stage 3: blur the AO to remove the 4x4 noise pattern (LearnOpenGL ssao_blur.fs).
#include "core/image.hpp"

namespace tessera::shaders {

// The 4x4 box: the mean of the 16 texels at offsets -2..1 in x and y, clamped at the borders.
// The window is centred on (x - 1/2, y - 1/2), so the result is shifted by half a pixel up
// and to the left; an even-sized window has no centre texel, and the 4x4 size is what
// cancels the 4x4 noise tile exactly.
float blur_box4(int x, int y, const ImageR32F& ao);

// The same 4x4 taps, each weighted by how close its view-space depth is to this pixel's:
// w = exp(-(dz / sigma)^2 / 2), sigma = half the SSAO radius, and background taps weigh 0.
// AO then does not bleed across silhouettes onto the surface behind (or in front), where the
// box blur smears it (a cross-bilateral filter: Tomasi & Manduchi 1998, Petschnigg et al. 2004).
float blur_bilateral4(int x, int y, const ImageR32F& ao, const ImageRGBA32F& position, float sigma);

}  // namespace tessera::shaders
