// The vectorised paths compiled for avx512, 16 lanes (compile flags: engine/CMakeLists.txt).
#include "simd/composite_wide_isa.hpp"
#include "simd/coverage_wide_isa.hpp"
#include "simd/gbuffer_wide_isa.hpp"
#include "simd/lighting_wide_isa.hpp"

namespace tessera::simd {

void lighting_wide_rows_avx512(const LightingWideFrame& f, int row_begin, int row_end) { lighting_rows<16>(f, row_begin, row_end); }

void composite_wide_rows_avx512(const CompositeWideFrame& f, int row_begin, int row_end) { composite_rows<16>(f, row_begin, row_end); }

void resolve_row_avx512(const CoverageRow& row) { resolve_row_lanes<8>(row); }
void barycentrics_row_avx512(const BarycentricRow& row) { barycentrics_row_lanes<8>(row); }

void gbuffer_wide_row_avx512(const GBufferWideRow& row) { gbuffer_row_lanes<16>(row); }

}  // namespace tessera::simd
