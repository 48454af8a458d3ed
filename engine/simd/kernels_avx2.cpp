// The rasterizer's vectorised visibility kernels and the frame check's row test compiled for
// avx2, 8 lanes (compile flags: engine/CMakeLists.txt).
#include "pipeline/frame_check_rules.hpp"
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_rect_avx2(const CoverageRect& rect) { resolve_rect_lanes<4>(rect); }
void barycentrics_row_avx2(const BarycentricRow& row) { barycentrics_row_lanes<4>(row); }
bool any_bad_row_avx2(check::RuleId rule, int channels, const float* p, int n) {
    return check::any_bad_row_lanes<8>(rule, channels, p, n);
}

}  // namespace tessera::simd
