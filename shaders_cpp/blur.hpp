#pragma once
// Stage 3: blur the AO to remove the 4x4 noise pattern (LearnOpenGL ssao_blur.fs).
#include <vector>

#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"

namespace tessera::shaders {

// What the shader read for one pixel, when asked (tessera trace): each tap and its weight.
struct BlurTap {
    int x, y;
    float ao, weight;
};
struct BlurTrace {
    std::vector<BlurTap> taps;
};

// The 4x4 box: the mean of the 16 texels at offsets -2..1 in x and y, clamped at the borders.
// The window is centred on (x - 1/2, y - 1/2), so the result is shifted by half a pixel up
// and to the left; an even-sized window has no centre texel, and the 4x4 size is what
// cancels the 4x4 noise tile exactly.
template <class Float>
Float blur_box4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, BlurTrace* trace);

// The same 4x4 taps, each weighted by how close its view-space depth is to this pixel's:
// w = exp(-(dz / sigma)^2 / 2), sigma = half the SSAO radius, and background taps weigh 0.
// AO then does not bleed across silhouettes onto the surface behind (or in front), where the
// box blur smears it (a cross-bilateral filter: Tomasi & Manduchi 1998, Petschnigg et al. 2004).
template <class Float>
Float blur_bilateral4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, const ImageRGBA32F& position, float sigma,
                               BlurTrace* trace);

struct BlurInputs {
    const ImageR32F& ao;
    const ImageRGBA32F* position = nullptr;  // the bilateral blur's depths
};
struct BlurUniforms {
    bool bilateral = false;
    float sigma = 0.05f;  // scene units
};

// The blur over a block of pixels, one (Float = float) or W at a time.
template <class Float>
void blur_block(const Block& block, const BlurInputs& in, const BlurUniforms& u, ImageR32F& out);

// One pixel, through the scalar instantiation (tests and graders).
inline float blur_box4(int x, int y, const ImageR32F& ao) { return blur_box4_fragment<float>({x, y, 1, 1}, ao, nullptr); }
inline float blur_bilateral4(int x, int y, const ImageR32F& ao, const ImageRGBA32F& position, float sigma) {
    return blur_bilateral4_fragment<float>({x, y, 1, 1}, ao, position, sigma, nullptr);
}

}  // namespace tessera::shaders
