// How the engine instantiates lab 6's rules: included at the end of coverage_rules.cpp, by the
// starter and the solution alike. The file is compiled once per instruction set
// (shaders_cpp/CMakeLists.txt, as the lane shaders are): the base object holds the rules for
// one triangle, which classify_coverage, the grader and `--threads 0` run, and every object the
// lanes its triangle setup runs (simd::kLanes64: 2 on SSE2, 4 on AVX2, 8 on AVX-512).
#include "simd/isa_namespace.hpp"
#include "simd/lanes.hpp"

namespace tessera::raster {

#if TESSERA_ISA_IS_BASE
template std::int64_t edge_function<std::int64_t>(Fixed2, Fixed2, Fixed2);
template bool is_top_left<std::int64_t>(Fixed2, Fixed2);
template Coverage classify_coverage<std::int64_t>(Fixed2, Fixed2, Fixed2, Fixed2);
#endif
template simd::I64<simd::kLanes64> edge_function<simd::I64<simd::kLanes64>>(Point<simd::I64<simd::kLanes64>>,
                                                                            Point<simd::I64<simd::kLanes64>>,
                                                                            Point<simd::I64<simd::kLanes64>>);
template MaskOf<simd::I64<simd::kLanes64>> is_top_left<simd::I64<simd::kLanes64>>(Point<simd::I64<simd::kLanes64>>,
                                                                                   Point<simd::I64<simd::kLanes64>>);

}  // namespace tessera::raster
