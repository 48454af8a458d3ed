#pragma once
// Stage 2c, half resolution only: the AO computed at every other pixel (the grid cell (i, j) at
// pixel (2i, 2j)) brought back to every pixel by nearest-depth upsampling. Of the (up to) four
// grid cells around a pixel, the one whose surface depth is closest to the pixel's own gives
// its AO, so AO does not bleed across silhouettes as bilinear upsampling would (the joint
// "nearest depth" upsampling of Bavoil & Sainz 2009's half-resolution HBAO).
#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"

namespace tessera::shaders {

struct UpsampleInputs {
    const ImageR32F& low;         // the AO grid: ((width + 1) / 2) x ((height + 1) / 2)
    const ImageR32F& view_depth;  // full resolution: view-space z, -infinity where nothing was drawn
};

// The AO of one invocation's pixels (one pixel, or W of a row): 1 where nothing was drawn.
template <class Float>
Float upsample_nearest_depth_fragment(const Invocation<Float>& inv, const UpsampleInputs& in);

// The upsampling over a block of full-resolution pixels (block.step 1).
template <class Float>
void upsample_block(const Block& block, const UpsampleInputs& in, ImageR32F& out);

inline float upsample_nearest_depth(int x, int y, const UpsampleInputs& in) {
    return upsample_nearest_depth_fragment<float>(Invocation<float>{x, y, 1, 1}, in);
}

}  // namespace tessera::shaders
