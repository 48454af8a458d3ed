#pragma once
// set_up_corners' body over Double: double, one vertex at a time (corner_batch.cpp), or
// simd::D64<W>, W at a time (each simd/kernels_<isa>.cpp, with its kLanes64).
#include <cstddef>
#include <cstdint>

#include "raster/corner_batch.hpp"
#include "raster/corner_terms.hpp"
#include "simd/lanes.hpp"

namespace tessera::raster {
inline namespace TESSERA_ISA_NAMESPACE {

template <class Double>
void set_up_corners_lanes(const CornerRun& r) {
    constexpr int W = simd::kLanesOf64<Double>;
    for (std::size_t first = 0; first < r.n; first += W) {
        // Lane l holds vertex first + l; lanes past the run's end repeat its last one.
        const int count = r.n - first < W ? static_cast<int>(r.n - first) : W;
        double x[W], y[W], z[W], w[W];
        for (int l = 0; l < W; ++l) {
            const glm::vec4& v = r.clip[first + static_cast<std::size_t>(l < count ? l : count - 1)];
            x[l] = v.x, y[l] = v.y, z[l] = v.z, w[l] = v.w;
        }
        const ClipCoordinates<Double> c{simd::from_lanes<Double>(x), simd::from_lanes<Double>(y), simd::from_lanes<Double>(z),
                                        simd::from_lanes<Double>(w)};
        const DoubleInt<Double> code = outcode_of(c, r.planes);
        const WindowTerms<Double> t = window_of(c, r.viewport);
        for (int l = 0; l < count; ++l) {
            auto k = static_cast<Outcode>(simd::lane(code, l));
            // Only a vertex inside every clip plane is divided and snapped: the others are the
            // clipper's, or dropped.
            if (!(k & (kClipPlaneBits | kNonFiniteBit))) {
                if (!simd::lane(t.ok, l))
                    k |= kUnsnappableBit;
                else
                    r.window[first + static_cast<std::size_t>(l)] = {
                        static_cast<std::int32_t>(simd::lane(t.x, l)), static_cast<std::int32_t>(simd::lane(t.y, l)),
                        static_cast<float>(simd::lane(t.z, l)), static_cast<float>(simd::lane(t.inv_w, l))};
            }
            r.codes[first + static_cast<std::size_t>(l)] = k;
        }
    }
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::raster
