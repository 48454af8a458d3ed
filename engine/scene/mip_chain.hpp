#pragma once
// A texture's mip chain, built once at load: each level is the one above reduced by a box
// filter over its exact footprint, so the chain is a pyramid of area averages of the image
// (Williams 1983, "Pyramidal Parametrics"). The sampler (shaders_cpp/texture.cpp) picks and
// blends levels by each pixel's UV derivatives.
#include "scene/scene.hpp"

namespace tessera {

// Fills tex.mips with levels 1 .. log2(max(width, height)), from tex.texels. Level k is
// max(1, floor(size / 2^k)) on each side (OpenGL 4.6, 8.14.3), so non-power-of-two images
// have a chain too: where a side is odd, each texel averages 2 + 1/n texels of the level above
// with fractional weights, keeping every texel's contribution equal to its area. Averages are
// of linear values (sRGB images are decoded first, as GL filters GL_SRGB8 textures).
void build_mip_chain(Texture& tex);

}  // namespace tessera
