#pragma once
// Which instantiation of a pass's shader runs this frame: the scalar one (one pixel at a time)
// or the lanes of the CPU's widest instruction set. Both are the same source (shaders_cpp/),
// so they give the same bits and nothing needs to be compared at run time; frame.json's
// shader_paths says which ran.
#include <optional>

#include "pipeline/frame.hpp"
#include "simd/isa.hpp"

namespace tessera {

// The instruction set for `stage`'s lanes, or none for the scalar instantiation: under
// --scalar-shaders, --threads 0 (the debugger's mode) and --break-pixel in that stage.
inline std::optional<simd::Isa> vector_isa(const RenderSettings& s, const char* stage) {
    if (s.scalar_shaders || s.threads == 0 || break_at(s, stage).x >= 0) return {};
    for (simd::Isa isa : simd::available_isas())
        if (simd::isa_name(isa) == s.lanes) return isa;
    return simd::available_isas().front();  // "auto" (validate() refuses an unknown name)
}

}  // namespace tessera
