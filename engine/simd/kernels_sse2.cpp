// The rasterizer's vectorised visibility kernels compiled for sse2, 4 lanes (compile flags: engine/CMakeLists.txt).
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_row_sse2(const CoverageRow& row) { resolve_row_lanes<2>(row); }
void barycentrics_row_sse2(const BarycentricRow& row) { barycentrics_row_lanes<2>(row); }

}  // namespace tessera::simd
