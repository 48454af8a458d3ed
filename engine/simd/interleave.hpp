#pragma once
// Moving between a buffer's interleaved texels (RGB32F, RGBA32F: C floats per pixel) and W-lane
// planes of one channel each, by two-source shuffles with constant masks. This is what lets
// the row kernels load and store whole vectors instead of gathering and scattering lane by
// lane; it is the engine's business, never the shader's.
#include <cstddef>
#include <cstring>
#include <utility>

#include "simd/lanes.hpp"

namespace tessera::simd {
inline namespace TESSERA_ISA_NAMESPACE {

// The two-source shuffle with constant lane indices Fn{}(0), ..., Fn{}(W - 1) (indices past W
// take from b), as __builtin_shufflevector, which GCC (12 and later) and Clang both have.
template <int W, class Fn, class V, std::size_t... J>
inline V shuffle(V a, V b, std::index_sequence<J...>) {
    return __builtin_shufflevector(a, b, Fn{}(static_cast<int>(J))...);
}
template <int W, class Fn, class V>
inline V shuffle(V a, V b) {
    return shuffle<W, Fn>(a, b, std::make_index_sequence<W>{});
}

// Channel Offset of the W pixels whose C channels (C = 2, 3 or 4) lie interleaved across
// v[0] .. v[C-1]: lane j = element C j + Offset of the vectors laid end to end.
template <int W, int C, int Offset, class V>
inline V deinterleave(const V (&v)[C]) {
    struct FromAB {  // the elements in v[0], v[1] (the others are don't-cares)
        constexpr int operator()(int j) const { return C * j + Offset < 2 * W ? C * j + Offset : 0; }
    };
    struct FromCD {  // the elements in v[2], v[3]
        constexpr int operator()(int j) const { return C * j + Offset >= 2 * W ? C * j + Offset - 2 * W : 0; }
    };
    struct ThenC {
        constexpr int operator()(int j) const { return C * j + Offset < 2 * W ? j : W + C * j + Offset - 2 * W; }
    };
    struct Pick {
        constexpr int operator()(int j) const { return C * j + Offset < 2 * W ? j : W + j; }
    };
    if constexpr (W == 4 && C == 3) {
        // SSE2 has no general two-source shuffle, only shufps (two lanes from each source, in
        // place), and GCC spills the general ones to the stack: three shufps per channel.
        const V a = v[0], b = v[1], c = v[2];  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
        if constexpr (Offset == 0) {
            return __builtin_shufflevector(__builtin_shufflevector(a, a, 0, 3, 4, 7), __builtin_shufflevector(b, c, 2, 2, 5, 5), 0, 1, 4, 6);
        } else if constexpr (Offset == 1) {
            return __builtin_shufflevector(__builtin_shufflevector(a, b, 1, 1, 4, 4), __builtin_shufflevector(b, c, 3, 3, 6, 6), 0, 2, 4, 6);
        } else {
            return __builtin_shufflevector(__builtin_shufflevector(a, b, 2, 2, 5, 5), __builtin_shufflevector(c, c, 0, 3, 4, 7), 0, 2, 4, 5);
        }
    }
    const V ab = shuffle<W, FromAB>(v[0], v[1]);
    if constexpr (C == 2) return ab;
    else if constexpr (C == 3) return shuffle<W, ThenC>(ab, v[2]);
    else return shuffle<W, Pick>(ab, shuffle<W, FromCD>(v[2], v[3]));
}

// Output vector K of the planes' texels interleaved: lane j is channel c of pixel p, where
// q = K W + j, p = q / C, c = q % C.
template <int W, int C, int K>
inline F<W> interleave(const F<W> (&plane)[C]) {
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
    const F<W> xy = shuffle<W, XY>(plane[0], plane[1]);
    if constexpr (C == 2) return xy;
    else if constexpr (C == 3) return shuffle<W, ThenZ>(xy, plane[2]);
    else return shuffle<W, ThenZW>(xy, shuffle<W, ZW>(plane[2], plane[3]));
}

// The C planes of n <= W pixels whose texels start at `in`.
template <int W, int C, std::size_t... K>
inline void load_planes(const float* in, int n, F<W> (&plane)[C], std::index_sequence<K...>) {
    F<W> raw[C];
    for (int k = 0; k < C; ++k) {
        const int floats = C * n - k * W;
        raw[k] = load_first<F<W>>(in + k * W, floats < 0 ? 0 : (floats > W ? W : floats));
    }
    ((plane[K] = deinterleave<W, C, static_cast<int>(K)>(raw)), ...);
}

template <int W, int C>
inline void load_planes(const float* in, int n, F<W> (&plane)[C]) {
    load_planes<W, C>(in, n, plane, std::make_index_sequence<C>{});
}

// Stores n <= W pixels' texels of C floats each from the planes, whole vectors at a time.
template <int W, int C, std::size_t... K>
inline void store_planes(float* out, const F<W> (&plane)[C], int n, std::index_sequence<K...>) {
    if (n == W) {
        // Each vector straight from its shuffle to the buffer: a memcpy of the array went
        // through a stack copy of it.
        (store_first(out + K * W, interleave<W, C, static_cast<int>(K)>(plane), W), ...);
        return;
    }
    const F<W> texels[C] = {interleave<W, C, static_cast<int>(K)>(plane)...};
    // A part vector's C n floats, by masked stores as load_planes reads them (an element loop
    // went through a stack copy of the texels, float by float).
    for (int k = 0; k < C; ++k) {
        const int floats = C * n - k * W;
        if (floats <= 0) break;
        store_first(out + k * W, texels[k], floats > W ? W : floats);
    }
}

template <int W, int C>
inline void store_planes(float* out, const F<W> (&plane)[C], int n) {
    store_planes<W, C>(out, plane, n, std::make_index_sequence<C>{});
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::simd
