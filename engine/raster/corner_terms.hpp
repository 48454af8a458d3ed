#pragma once
// What the front end computes once per vertex, written once over the lane type, as setup is
// (setup_terms.hpp): Double = double for one vertex (outcode, to_window, the clipper) or
// 64-bit lanes (simd::D64<W>) for W vertices at once (corner_batch.hpp). Every operation is
// the IEEE-754 double operation the scalar code performs, lane by lane, in the same order
// (the build turns FMA contraction off), so the lanes give every vertex the same bits.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/vec4.hpp>

#include "raster/clipper.hpp"
#include "raster/coverage_rules.hpp"
#include "raster/fixed_point.hpp"
#include "raster/setup.hpp"
#include "simd/isa_namespace.hpp"

namespace tessera::raster {
inline namespace TESSERA_ISA_NAMESPACE {

// The integer as wide as Double: std::int64_t for one vertex, 64-bit integer lanes for W (a
// comparison of either gives MaskOf<Double>, coverage_rules.hpp).
template <class Double> using DoubleInt = std::conditional_t<std::is_same_v<Double, double>, std::int64_t, MaskOf<Double>>;

// A clip-space vertex, its float coordinates widened to double (exactly).
template <class Double>
struct ClipCoordinates {
    Double x, y, z, w;
};

// One vertex's coordinates, widened.
inline ClipCoordinates<double> widen(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

// The near plane implies w >= znear > 0 for every real point, but the degenerate clip-space
// point (0, 0, 0, 0), a vertex at the eye, lies on it; this plane removes it, so no vertex
// reaches the divide with w = 0 (found by the fuzzer: NaN window coordinates).
constexpr double kMinW = 1e-30;

// Plane i's signed distance, inside when >= 0. In double, so that classification and the
// clipper's intersections agree, and clipping vertices 10^6 viewports away still places the
// new vertex to a fraction of a pixel.
template <class Double>
inline Double clip_distance(int plane, const ClipCoordinates<Double>& v, const ClipPlanes& p) {
    const double gx = p.guard_x, gy = p.guard_y;
    switch (plane) {
        case 0: return v.w - kMinW;
        case 1: return p.reversed_depth ? v.w - v.z : v.z + v.w;  // near
        case 2: return p.reversed_depth ? v.z : v.w - v.z;        // far
        case 3: return gx * v.w - v.x;                            // guard band right
        case 4: return gx * v.w + v.x;                            // guard band left
        case 5: return gy * v.w - v.y;                            // guard band top
        default: return gy * v.w + v.y;                           // guard band bottom
    }
}

// The view frustum's x/y sides, only for trivial rejection: w - x and so on, whose sign is
// the same in double as in the coordinates' float (exact differences keep their sign).
template <class Double>
inline Double frustum_side(int side, const ClipCoordinates<Double>& v) {
    switch (side) {
        case 0: return v.w - v.x;
        case 1: return v.w + v.x;
        case 2: return v.w - v.y;
        default: return v.w + v.y;
    }
}

// Whether a value is finite: x - x is 0 for every finite x and NaN for NaN and the infinities.
template <class Double> inline MaskOf<Double> finite(Double x) { return x - x == 0.0; }

// The vertex's outcode (clipper.hpp), as an integer per lane.
template <class Double>
inline DoubleInt<Double> outcode_of(const ClipCoordinates<Double>& v, const ClipPlanes& planes) {
    const DoubleInt<Double> none{};
    const MaskOf<Double> all_finite = finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w);
    DoubleInt<Double> code = all_finite ? none : none + kNonFiniteBit;
    // !(d >= 0) also counts NaN as outside.
    for (int i = 0; i < kClipPlaneCount; ++i) code |= !(clip_distance(i, v, planes) >= 0.0) ? none + (1 << i) : none;
    for (int s = 0; s < 4; ++s) code |= frustum_side(s, v) < 0.0 ? none + (1 << (kClipPlaneCount + s)) : none;
    return code;
}

// The nearest integer, ties to even, as std::nearbyint in the default rounding mode; on lanes
// by adding and subtracting 1.5 * 2^52, exact for |x| < 2^51 (every coordinate that snaps).
template <class Double>
inline Double round_even(Double x) {
    if constexpr (std::is_same_v<Double, double>) return std::nearbyint(x);
    else return (x + 0x1.8p52) - 0x1.8p52;
}

// The vertex divided by w, through the viewport transform and snapped to 16.8 fixed point
// (window y points down), for a vertex with w > 0.
template <class Double>
struct WindowTerms {
    MaskOf<Double> ok;  // false where it cannot be snapped (NaN, or past kMaxWindowCoordinate)
    Double x, y;            // snapped, 16.8 fixed point (integers; 0 where not ok)
    Double z;               // window depth
    Double inv_w;
};

template <class Double>
inline WindowTerms<Double> window_of(const ClipCoordinates<Double>& c, const Viewport& vp) {
    WindowTerms<Double> t;
    t.inv_w = 1.0 / c.w;
    const Double nx = c.x * t.inv_w, ny = c.y * t.inv_w, nz = c.z * t.inv_w;
    const Double wx = (nx * 0.5 + 0.5) * vp.width, wy = (0.5 - ny * 0.5) * vp.height;  // window y points down
    // The clipper guarantees w > 0 and window coordinates inside the guard band, within
    // +-2^15 pixels (fixed_point.hpp); this keeps a caller that skipped it from converting
    // NaN or a value past the 16.8 format's range to an integer (undefined behaviour).
    t.ok = wx < kMaxWindowCoordinate && wx > -kMaxWindowCoordinate && wy < kMaxWindowCoordinate && wy > -kMaxWindowCoordinate &&
           finite(nz);
    const double scale = static_cast<double>(kSubpixelScale);
    const Double zero{};
    t.x = t.ok ? round_even(wx * scale) : zero;
    t.y = t.ok ? round_even(wy * scale) : zero;
    t.z = vp.reversed_depth ? nz : nz * 0.5 + 0.5;
    return t;
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::raster
