// The vectorised paths compiled for sse2, 4 lanes (compile flags: engine/CMakeLists.txt).
#include "simd/coverage_wide_isa.hpp"
#include "simd/gbuffer_wide_isa.hpp"

namespace tessera::simd {

void resolve_row_sse2(const CoverageRow& row) { resolve_row_lanes<2>(row); }
void barycentrics_row_sse2(const BarycentricRow& row) { barycentrics_row_lanes<2>(row); }

void gbuffer_wide_row_sse2(const GBufferWideRow& row) { gbuffer_row_lanes<4>(row); }

}  // namespace tessera::simd
