#pragma once
// The body of the vectorised G-buffer shading (simd/gbuffer_wide.hpp), included by each
// kernels_<isa>.cpp with a lane count W.

#include "simd/gbuffer_wide.hpp"
#include "simd/interleave.hpp"

namespace tessera::simd {
namespace {

template <int W>
void gbuffer_row_lanes(const GBufferWideRow& r) {
    const float* c = r.corners;
    const int s = r.stride;
    for (int x = 0; x < r.count; x += W) {
        const int n = r.count - x < W ? r.count - x : W;
        const F<W> w0 = load_first<F<W>>(r.w[0] + x, n), w1 = load_first<F<W>>(r.w[1] + x, n), w2 = load_first<F<W>>(r.w[2] + x, n);
        // make_fragment's interpolation, term by term.
        auto at = [&](int k) { return w0 * c[k] + w1 * c[s + k] + w2 * c[2 * s + k]; };
        if (r.position >= 0) {
            const F<W> texel[4] = {at(r.position), at(r.position + 1), at(r.position + 2), splat<W>(1.0f)};
            store_planes<W, 4>(r.position_out + 4 * x, texel, n);
        }
        if (r.normal >= 0) {
            F<W> nx = at(r.normal), ny = at(r.normal + 1), nz = at(r.normal + 2);
            const F<W> len = sqrt<W>(nx * nx + ny * ny + nz * nz);
            const I<W> usable = (len > 1e-20f) & is_finite<W>(len);
            nx = select<W>(usable, nx / len, splat<W>(0.0f));
            ny = select<W>(usable, ny / len, splat<W>(0.0f));
            nz = select<W>(usable, nz / len, splat<W>(1.0f));
            if (r.flip_normal) nx = -nx, ny = -ny, nz = -nz;
            const F<W> texel[3] = {nx, ny, nz};
            store_planes<W, 3>(r.normal_out + 3 * x, texel, n);
        }
    }
}

}  // namespace
}  // namespace tessera::simd
