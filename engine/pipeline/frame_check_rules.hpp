#pragma once
// What each checked buffer must hold (pipeline/frame_check.hpp), written once over the lane
// type as a shader is: for one texel (Float = float) or for W texels' values of one channel at
// a time (simd::F<W>), and the row test built on it. frame_checks.cpp finds and words the first
// bad texel one at a time; simd/kernels_<isa>.cpp compile the row test at each instruction
// set's width (check::any_bad_row), which runs inside the passes, block by block.
#include <cmath>
#include <string>

#include "simd/interleave.hpp"
#include "simd/isa.hpp"
#include "simd/lanes.hpp"

namespace tessera::check {

// The rules, by name, for the dispatch to the row test of one instruction set.
enum class RuleId { Finite, UnitInterval, UnitNormal };

// Whether any of n texels of `channels` floats each from p breaks the rule: on the widest
// lanes this CPU has (simd/dispatch.cpp), or on the lanes of one instruction set it has.
bool any_bad_row(RuleId rule, int channels, const float* p, int n);
bool any_bad_row_on(simd::Isa isa, RuleId rule, int channels, const float* p, int n);

inline namespace TESSERA_ISA_NAMESPACE {

template <class Float>
simd::MaskOf<Float> nonfinite(Float v) {  // every exponent bit set
    return (simd::bits_of(v) & 0x7f800000) == 0x7f800000;
}

// Position, lighting: every channel finite (position's w, 0 or 1, included); a test of each
// float on its own, so it runs on the texels' floats as they lie.
struct Finite {
    static constexpr RuleId kId = RuleId::Finite;
    static constexpr bool kPerFloat = true;
    template <class Float> static simd::MaskOf<Float> bad(const Float& v) { return nonfinite(v); }
    static std::string why(const float*) { return "is not finite"; }
};
// AO: in [0, 1], and not NaN.
struct UnitInterval {
    static constexpr RuleId kId = RuleId::UnitInterval;
    static constexpr bool kPerFloat = true;
    template <class Float> static simd::MaskOf<Float> bad(const Float& v) { return (v < 0.0f) | (v > 1.0f) | (v != v); }
    static std::string why(const float* v) { return "is " + std::to_string(*v) + ", outside [0, 1]"; }
};
// Normal: unit length within 1e-3 (tested on its square, (1 +- 1e-3)^2), or zero
// where nothing was drawn.
struct UnitNormal {
    static constexpr RuleId kId = RuleId::UnitNormal;
    static constexpr bool kPerFloat = false;
    template <class Float>
    static simd::MaskOf<Float> bad(const Float& x, const Float& y, const Float& z) {
        const Float len2 = x * x + y * y + z * z;
        // A NaN or infinite channel makes the square NaN or infinite, which fails too.
        return ((len2 < 0.998001f) | (len2 > 1.002001f) | (len2 != len2)) & (len2 != 0.0f);
    }
    static std::string why(const float* n) {
        if (nonfinite(n[0]) | nonfinite(n[1]) | nonfinite(n[2])) return "is not finite";
        return "is not unit length (" + std::to_string(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])) + ")";
    }
};

template <class Rule, int C>
bool texel_bad(const float* t) {
    if constexpr (Rule::kPerFloat) {
        bool bad = false;
        for (int k = 0; k < C; ++k) bad |= static_cast<bool>(Rule::bad(t[k]));
        return bad;
    } else {
        return Rule::bad(t[0], t[1], t[2]);
    }
}

// Whether any of n texels of C floats from p is bad: W texels at a time, branch-free, then the
// rest one by one.
template <class Rule, int C, int W>
bool any_bad(const float* p, int n) {
    simd::I<W> any{};
    int x = 0;
    for (; x + W <= n; x += W) {
        simd::F<W> v[C];
        __builtin_memcpy(v, p + C * x, sizeof v);
        if constexpr (Rule::kPerFloat) {
            for (int k = 0; k < C; ++k) any |= Rule::bad(v[k]);
        } else {
            any |= Rule::bad(simd::deinterleave<W, C, 0>(v), simd::deinterleave<W, C, 1>(v), simd::deinterleave<W, C, 2>(v));
        }
    }
    bool bad = simd::any(any);
    for (; x < n; ++x) bad |= texel_bad<Rule, C>(p + C * x);
    return bad;
}

// any_bad_row on W lanes. A per-float rule reads the texels' floats as one run.
template <int W>
bool any_bad_row_lanes(RuleId rule, int channels, const float* p, int n) {
    switch (rule) {
        case RuleId::UnitNormal: return any_bad<UnitNormal, 3, W>(p, n);
        case RuleId::UnitInterval: return any_bad<UnitInterval, 1, W>(p, n * channels);
        case RuleId::Finite: break;
    }
    return any_bad<Finite, 1, W>(p, n * channels);
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::check
