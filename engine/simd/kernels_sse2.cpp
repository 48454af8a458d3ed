// The rasterizer's vectorised visibility kernels and per-vertex setup, and the frame check's row
// test, compiled for sse2, 4 lanes (compile flags: engine/CMakeLists.txt).
#include "pipeline/frame_check_rules.hpp"
#include "raster/corner_batch_lanes.hpp"
#include "simd/coverage_wide_isa.hpp"

namespace tessera::simd {

void resolve_list_sse2(const CoverageList& list) { resolve_list_lanes<2>(list); }
void barycentrics_runs_sse2(const BarycentricRuns& runs) { barycentrics_runs_lanes<2>(runs); }
bool any_bad_row_sse2(check::RuleId rule, int channels, const float* p, int n) {
    return check::any_bad_row_lanes<4>(rule, channels, p, n);
}

void set_up_corners_sse2(const raster::CornerRun& run) { raster::set_up_corners_lanes<D64<kLanes64>>(run); }

}  // namespace tessera::simd
