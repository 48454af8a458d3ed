// The rasterizer's vectorised visibility kernels compiled for avx512, 16 lanes (compile flags: engine/CMakeLists.txt).
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_row_avx512(const CoverageRow& row) { resolve_row_lanes<8>(row); }
void barycentrics_row_avx512(const BarycentricRow& row) { barycentrics_row_lanes<8>(row); }

}  // namespace tessera::simd
