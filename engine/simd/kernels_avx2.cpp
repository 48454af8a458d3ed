// The rasterizer's vectorised visibility kernels compiled for avx2, 8 lanes (compile flags: engine/CMakeLists.txt).
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_row_avx2(const CoverageRow& row) { resolve_row_lanes<4>(row); }
void barycentrics_row_avx2(const BarycentricRow& row) { barycentrics_row_lanes<4>(row); }

}  // namespace tessera::simd
