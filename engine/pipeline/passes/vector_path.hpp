#pragma once
// What the passes with a vectorised copy of their shader (engine/simd/) share: when that copy
// may run, and the per-frame check that it still gives what the scalar shader gives.
//
// The scalar shader in shaders_cpp/ is the reference, and it is what a student edits. The
// vectorised copy reproduces it bit for bit, so each frame re-runs the scalar shader on a
// spread-out sample of pixels and compares bits: an edited shader is then noticed, and the
// pass redoes the frame with it instead of silently showing the old one.
#include <cstdint>
#include <cstring>
#include <optional>

#include "pipeline/frame.hpp"
#include "simd/isa.hpp"

namespace tessera {

// The instruction set for `stage`'s vectorised path, or none: the scalar shader runs under
// --scalar-shaders, --threads 0 (the debugger's mode) and --break-pixel in that stage.
inline std::optional<simd::Isa> vector_isa(const RenderSettings& s, const char* stage) {
    if (s.scalar_shaders || s.threads == 0 || break_at(s, stage).x >= 0) return {};
    return simd::available_isas().front();
}

// The first of `count` pixels of `out` (a Weyl sequence over the image, golden-ratio step:
// every pixel of a small image, well spread on a large one) where scalar_at(x, y) differs in
// any bit from what the vectorised path wrote; -1 if none does.
template <class Texel, class ScalarAt>
std::int64_t first_mismatch(const Image<Texel>& out, int count, const ScalarAt& scalar_at) {
    const auto n = static_cast<std::uint64_t>(out.width()) * static_cast<std::uint64_t>(out.height());
    for (int k = 0; k < count && n > 0; ++k) {
        const std::uint64_t i = (static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ull >> 11) % n;
        const int x = static_cast<int>(i % static_cast<std::uint64_t>(out.width()));
        const int y = static_cast<int>(i / static_cast<std::uint64_t>(out.width()));
        const Texel scalar = scalar_at(x, y);
        if (std::memcmp(&scalar, &out.at(x, y), sizeof(Texel)) != 0) return static_cast<std::int64_t>(i);
    }
    return -1;
}

// How many pixels each frame's check compares.
constexpr int kVectorPathChecks = 256;

}  // namespace tessera
