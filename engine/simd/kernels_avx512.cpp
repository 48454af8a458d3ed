// The rasterizer's vectorised visibility kernels and per-vertex setup, and the frame check's row
// test, compiled for avx512, 16 lanes (compile flags: engine/CMakeLists.txt).
#include "pipeline/frame_check_rules.hpp"
#include "raster/corner_batch_lanes.hpp"
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_list_avx512(const CoverageList& list) { resolve_list_lanes<8>(list); }
void barycentrics_runs_avx512(const BarycentricRuns& runs) { barycentrics_runs_lanes<8>(runs); }
bool any_bad_row_avx512(check::RuleId rule, int channels, const float* p, int n) {
    return check::any_bad_row_lanes<16>(rule, channels, p, n);
}

void set_up_corners_avx512(const raster::CornerRun& run) { raster::set_up_corners_lanes<D64<kLanes64>>(run); }

}  // namespace tessera::simd
