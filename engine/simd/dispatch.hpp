#pragma once
// Which instantiation of a shader runs: the scalar one (float: one pixel at a time, what the
// debugger steps through) or the lane type of the widest instruction set this CPU has.
#include <optional>

#include "simd/isa.hpp"
#include "simd/lanes.hpp"

namespace tessera::simd {

// Calls fn.template operator()<Float>() with Float = float when isa is empty, else the lane
// type of `isa`. The instantiations themselves live in the shader objects of each instruction
// set (shaders_cpp/CMakeLists.txt); only pointers and references cross into them.
template <class Fn>
void with_lane_type(std::optional<Isa> isa, Fn&& fn) {
    if (!isa) return fn.template operator()<float>();
    switch (*isa) {
#if defined(__x86_64__)
        case Isa::Avx512x16: return fn.template operator()<F<16>>();
        case Isa::Avx2x8: return fn.template operator()<F<8>>();
#else
        case Isa::Avx512x16:
        case Isa::Avx2x8:
#endif
        case Isa::Sse2x4: break;
    }
    fn.template operator()<F<4>>();
}

// "scalar", or the instruction set's name, for frame.json's shader_paths.
inline std::string path_name(std::optional<Isa> isa) { return isa ? isa_name(*isa) : "scalar"; }

}  // namespace tessera::simd
