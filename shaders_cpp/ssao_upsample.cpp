// Stage 2c, nearest-depth upsampling: one source for one pixel (Float = float) and W pixels.
#include "shaders_cpp/ssao_upsample.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {

template <class Float>
Float upsample_nearest_depth_fragment(const Invocation<Float>& inv, const UpsampleInputs& in) {
    using Int = IntOf<Float>;
    const Float own_z = texel(in.view_depth, inv);
    // The grid cell at or left of (above) the pixel, and its neighbour on the pixel's side:
    // an odd pixel lies between cells i0 and i0 + 1, an even one on cell i0, beside i0 - 1
    // (clamped at the borders, where the two are the same cell). Lanes past the invocation's
    // count, beyond the right edge, are clamped to it: never stored, they must still read
    // inside the images.
    // (The lanes of an invocation share a row, so the rows are plain integers. x / 2 and
    // x != 2 i0, not x >> 1 and x & 1: clang 14 crashes on the shifts' form in the fuzz build.)
    const int width = in.view_depth.width();
    const Int x = min(inv.pixel_x(), Int{} + (width - 1));
    const Int i0 = x / 2;
    const Int i1 = select(x != i0 * 2, min(i0 + 1, Int{} + (in.low.width() - 1)), max(i0 - 1, Int{} + 0));
    const int y = inv.j * inv.step, row0 = y >> 1;
    const int row1 = (y & 1) != 0 ? std::min(row0 + 1, in.low.height() - 1) : std::max(row0 - 1, 0);
    const Int j0 = Int{} + row0, j1 = Int{} + row1;
    // Of the four cells, in this order (the first of equally near cells wins), the one whose
    // surface (the full-resolution pixel it was computed at) is nearest in depth. A background
    // cell (depth -infinity) is never nearer; if all four are, the first cell is used.
    const Int cells_i[4] = {i0, i1, i0, i1}, cells_j[4] = {j0, j0, j1, j1};
    Int best = j0 * in.low.width() + i0;
    Float best_dz = Float{} + __builtin_inff();
    for (int c = 0; c < 4; ++c) {
        const Float dz = abs(texel_at<Float>(in.view_depth, cells_i[c] * 2, cells_j[c] * 2) - own_z);
        const MaskOf<Float> nearer = dz < best_dz;
        best_dz = select(nearer, dz, best_dz);
        best = select(nearer, cells_j[c] * in.low.width() + cells_i[c], best);
    }
    // Nothing drawn here: nothing to occlude.
    return select(own_z == -__builtin_inff(), Float{} + 1.0f, simd::gather<Float>(in.low.data(), best));
}
TESSERA_SCALAR_ONLY(template float upsample_nearest_depth_fragment<float>(const Invocation<float>&, const UpsampleInputs&);)

template <class Float>
void upsample_block(const Block& block, const UpsampleInputs& in, ImageR32F& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, upsample_nearest_depth_fragment(inv, in)); });
}
TESSERA_SHADER_ENTRY(upsample_block, const Block&, const UpsampleInputs&, ImageR32F&)

}  // namespace tessera::shaders
