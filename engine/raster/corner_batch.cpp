#include "raster/corner_batch.hpp"

#include "raster/corner_batch_lanes.hpp"

namespace tessera::simd {

// simd/kernels_<isa>.cpp: set_up_corners_lanes on that instruction set's 64-bit lanes.
void set_up_corners_sse2(const raster::CornerRun& run);
void set_up_corners_avx2(const raster::CornerRun& run);
void set_up_corners_avx512(const raster::CornerRun& run);

}  // namespace tessera::simd

namespace tessera::raster {

void set_up_corners(std::optional<simd::Isa> isa, const CornerRun& run) {
    if (!isa) return set_up_corners_lanes<double>(run);
    switch (*isa) {
        case simd::Isa::Avx512x16: return simd::set_up_corners_avx512(run);
        case simd::Isa::Avx2x8: return simd::set_up_corners_avx2(run);
        case simd::Isa::Sse2x4: break;
    }
    simd::set_up_corners_sse2(run);
}

}  // namespace tessera::raster
