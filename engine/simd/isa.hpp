#pragma once
// The instruction sets the vectorised paths (engine/simd/) are compiled for, and which of
// them this CPU runs. Each path is compiled once per set (kernels_<isa>.cpp) and picked at
// run time, so one binary uses AVX-512 where there is one and still runs everywhere.
#include <string>
#include <vector>

namespace tessera::simd {

// Named by their 32-bit lane counts; the 64-bit paths (coverage_wide) use half as many lanes.
// Avx512x16 needs AVX-512F and DQ.
enum class Isa { Sse2x4, Avx2x8, Avx512x16 };
constexpr int float_lanes(Isa isa) { return isa == Isa::Avx512x16 ? 16 : isa == Isa::Avx2x8 ? 8 : 4; }

// Instruction sets this build has a path for and this CPU runs, widest first.
std::vector<Isa> available_isas();
std::string isa_name(Isa isa);  // "sse2x4", "avx2x8", "avx512x16"

}  // namespace tessera::simd
