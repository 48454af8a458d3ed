#pragma once
// The body of the vectorised G-buffer shading (simd/gbuffer_wide.hpp), included by each
// kernels_<isa>.cpp with a lane count W.
#include <cstring>
#include <utility>

#include "simd/gbuffer_wide.hpp"
#include "simd/lanes.hpp"

namespace tessera::simd {
namespace {

// Output vector K of W pixels' texels of C floats each (C = 3 or 4), from W-lane planes: lane
// j is component c of pixel p, where q = K W + j, p = q / C, c = q % C. Two-source shuffles
// with constant masks interleave the planes (the engine's business, not the shader's).
template <int W, int C, int K>
inline F<W> interleaved(const F<W> (&plane)[C]) {
    constexpr auto lanes = std::make_index_sequence<W>{};
    struct Pixel {
        constexpr int operator()(int j) const { return (K * W + j) / C; }
    };
    struct Comp {
        constexpr int operator()(int j) const { return (K * W + j) % C; }
    };
    struct XY {  // x from plane 0, y from plane 1 (the other lanes are don't-cares)
        constexpr int operator()(int j) const { return Comp{}(j) == 0 ? Pixel{}(j) : W + Pixel{}(j); }
    };
    struct ZW {  // z from plane 2, w from plane 3
        constexpr int operator()(int j) const { return Comp{}(j) == 2 ? Pixel{}(j) : W + Pixel{}(j); }
    };
    struct ThenZ {  // x and y kept, z from plane 2
        constexpr int operator()(int j) const { return Comp{}(j) < 2 ? j : W + Pixel{}(j); }
    };
    struct ThenZW {  // x and y kept, z and w from the ZW vector
        constexpr int operator()(int j) const { return Comp{}(j) < 2 ? j : W + j; }
    };
    const F<W> xy = __builtin_shuffle(plane[0], plane[1], mask_of<W, XY>(lanes));
    if constexpr (C == 3) return __builtin_shuffle(xy, plane[2], mask_of<W, ThenZ>(lanes));
    else return __builtin_shuffle(xy, __builtin_shuffle(plane[2], plane[3], mask_of<W, ZW>(lanes)), mask_of<W, ThenZW>(lanes));
}

// Stores n <= W pixels' texels of C floats each, whole vectors at a time.
template <int W, int C, std::size_t... K>
inline void store_interleaved(float* out, const F<W> (&plane)[C], int n, std::index_sequence<K...>) {
    const F<W> texels[C] = {interleaved<W, C, static_cast<int>(K)>(plane)...};
    if (n == W) std::memcpy(out, texels, sizeof texels);
    else for (int i = 0; i < C * n; ++i) out[i] = texels[i / W][i % W];
}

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
            store_interleaved<W, 4>(r.position_out + 4 * x, texel, n, std::make_index_sequence<4>{});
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
            store_interleaved<W, 3>(r.normal_out + 3 * x, texel, n, std::make_index_sequence<3>{});
        }
    }
}

}  // namespace
}  // namespace tessera::simd
