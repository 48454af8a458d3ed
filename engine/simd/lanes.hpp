#pragma once
// W float or int lanes as one value (GCC/Clang vector extensions), the building block of the
// engine's vectorised ("SPMD on SIMD") fast paths: a shader's per-pixel code, written once per
// lane, runs for W pixels at a time. Compiled for the baseline (W = 4, SSE2), AVX2 (W = 8) or
// AVX-512 (W = 16) by the translation unit that includes it.
//
// Every operation is the IEEE-754 operation the scalar shader performs, lane by lane, with
// the same rounding: +, -, *, / and sqrt are correctly rounded in both, and the build turns
// off FMA contraction (-ffp-contract=off), so a vectorised path can reproduce a scalar shader
// bit for bit. Include this header only from files compiled for one ISA (engine/simd/*_isa.cpp)
// and keep everything they define internal: an inline function compiled for AVX-512 must
// never be the copy the linker picks for the rest of the program.
#include <cstddef>
#include <cstdint>
#include <utility>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace tessera::simd {

template <int W>
struct Lanes {
    typedef float F __attribute__((vector_size(4 * W)));
    typedef std::int32_t I __attribute__((vector_size(4 * W)));
};

template <int W> using F = typename Lanes<W>::F;
template <int W> using I = typename Lanes<W>::I;

// A comparison of lanes gives -1 (all bits set) where true and 0 where false.
template <int W>
inline F<W> select(I<W> mask, F<W> if_true, F<W> if_false) {
    return reinterpret_cast<F<W>>((reinterpret_cast<I<W>>(if_true) & mask) | (reinterpret_cast<I<W>>(if_false) & ~mask));
}
template <int W>
inline I<W> select(I<W> mask, I<W> if_true, I<W> if_false) {
    return (if_true & mask) | (if_false & ~mask);
}

template <int W> inline F<W> splat(float v) { return F<W>{} + v; }
template <int W> inline I<W> splat_int(std::int32_t v) { return I<W>{} + v; }

// 0, 1, ..., W-1.
template <int W>
inline I<W> lane_index() {
    I<W> r{};
    for (int l = 0; l < W; ++l) r[l] = l;
    return r;
}

// glm::min and glm::max, operand order included: min(a, b) = b < a ? b : a.
template <int W> inline F<W> min(F<W> a, F<W> b) { return select<W>(b < a, b, a); }
template <int W> inline F<W> max(F<W> a, F<W> b) { return select<W>(a < b, b, a); }
template <int W> inline F<W> clamp(F<W> x, F<W> lo, F<W> hi) { return min<W>(max<W>(x, lo), hi); }

template <int W>
inline F<W> abs(F<W> x) {
    return reinterpret_cast<F<W>>(reinterpret_cast<I<W>>(x) & splat_int<W>(0x7fffffff));
}

// std::isfinite, lane by lane (false for NaN and for +-infinity).
template <int W> inline I<W> is_finite(F<W> x) { return abs<W>(x) <= splat<W>(3.40282347e+38f); }

// Correctly rounded square root, as std::sqrt.
template <int W>
inline F<W> sqrt(F<W> x) {
#if defined(__AVX512F__)
    if constexpr (W == 16) return reinterpret_cast<F<W>>(_mm512_mask_sqrt_ps(reinterpret_cast<__m512>(x), 0xFFFF, reinterpret_cast<__m512>(x)));
#endif
#if defined(__AVX__)
    if constexpr (W == 8) return reinterpret_cast<F<W>>(_mm256_sqrt_ps(reinterpret_cast<__m256>(x)));
#endif
#if defined(__SSE2__)
    if constexpr (W == 4) return reinterpret_cast<F<W>>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#endif
    F<W> r{};
    for (int l = 0; l < W; ++l) r[l] = __builtin_sqrtf(x[l]);
    return r;
}

// Truncation toward zero, as static_cast<int>(float) (lanes must be within int's range).
template <int W> inline I<W> to_int(F<W> x) { return __builtin_convertvector(x, I<W>); }

// base[index[l]] for every lane l (a gather). Each index must be valid.
template <int W>
inline F<W> gather(const float* base, I<W> index) {
#if defined(__AVX512F__)
    // The masked forms with a defined fallback: GCC 12's unmasked ones read an "undefined"
    // register and trip -Wuninitialized.
    if constexpr (W == 16)
        return reinterpret_cast<F<W>>(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), 0xFFFF, reinterpret_cast<__m512i>(index), base, 4));
#endif
#if defined(__AVX2__)
    if constexpr (W == 8) return reinterpret_cast<F<W>>(_mm256_i32gather_ps(base, reinterpret_cast<__m256i>(index), 4));
#endif
    F<W> r{};
    for (int l = 0; l < W; ++l) r[l] = base[index[l]];
    return r;
}

// The bytes at base + offset[l]; base must have 3 readable bytes after the last one asked for.
template <int W>
inline I<W> gather_bytes(const std::uint8_t* base, I<W> offset) {
#if defined(__AVX512F__)
    if constexpr (W == 16)
        return reinterpret_cast<I<W>>(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xFFFF, reinterpret_cast<__m512i>(offset), base, 1)) & 0xff;
#endif
#if defined(__AVX2__)
    if constexpr (W == 8)
        return reinterpret_cast<I<W>>(_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), reinterpret_cast<__m256i>(offset), 1)) & 0xff;
#endif
    I<W> r{};
    for (int l = 0; l < W; ++l) r[l] = base[offset[l]];
    return r;
}

// The 32-bit words at byte offsets 4 * index[l] from base (e.g. RGBA8 texels), as integers.
template <int W>
inline I<W> gather_words(const void* base, I<W> index) {
#if defined(__AVX512F__)
    if constexpr (W == 16)
        return reinterpret_cast<I<W>>(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xFFFF, reinterpret_cast<__m512i>(index), base, 4));
#endif
#if defined(__AVX2__)
    if constexpr (W == 8)
        return reinterpret_cast<I<W>>(_mm256_i32gather_epi32(static_cast<const int*>(base), reinterpret_cast<__m256i>(index), 4));
#endif
    I<W> r{};
    for (int l = 0; l < W; ++l) {
        std::int32_t word;
        __builtin_memcpy(&word, static_cast<const unsigned char*>(base) + 4 * static_cast<std::ptrdiff_t>(index[l]), sizeof word);
        r[l] = word;
    }
    return r;
}

// The first n elements of a vector from p (the other lanes zero), and back. Whole vectors go
// by a fixed-size copy: a variable-size memcpy compiles to `rep movs`, which takes tens of
// cycles to start, several times a row kernel's whole per-vector work.
template <class V, class T>
inline V load_first(const T* p, int n) {
    V v{};
    if (n == static_cast<int>(sizeof(V) / sizeof(T))) __builtin_memcpy(&v, p, sizeof v);
    else for (int l = 0; l < n; ++l) v[l] = p[l];
    return v;
}

template <class V, class T>
inline void store_first(T* p, const V& v, int n) {
    if (n == static_cast<int>(sizeof(V) / sizeof(T))) __builtin_memcpy(p, &v, sizeof v);
    else for (int l = 0; l < n; ++l) p[l] = v[l];
}

// A constant mask for __builtin_shuffle: lane j holds Fn{}(j).
template <int W, class Fn, std::size_t... J>
constexpr I<W> mask_of(std::index_sequence<J...>) {
    return I<W>{Fn{}(static_cast<int>(J))...};
}

}  // namespace tessera::simd
