#pragma once
// Triangle setup's arithmetic, written once over the coordinate type, as lab 6's rules are
// (coverage_rules.hpp): Int = std::int64_t sets up one triangle (setup_triangle, and what a
// student steps through under --threads 0), Int = 64-bit lanes sets up one triangle per lane
// (setup_batch.hpp). Every value is an exact integer, so the lanes decide each triangle as
// the scalar code does, bit for bit. On lanes, `?:` picks lane by lane and `!` negates a mask
// (GCC's and Clang's vector extensions), so one text serves both.
#include <cstdint>

#include "raster/coverage_rules.hpp"
#include "raster/fixed_point.hpp"
#include "raster/setup.hpp"
#include "simd/isa_namespace.hpp"
#include "simd/lanes.hpp"

namespace tessera::raster {
// (Named per instruction set, as every inline template compiled for one: isa_namespace.hpp.)
inline namespace TESSERA_ISA_NAMESPACE {

// The smallest pixel index whose centre (256 p + 128) is >= v, and the largest whose centre
// is <= v: ceil((v - 128) / 256) and floor((v - 128) / 256), by arithmetic shifts.
template <class Int> inline Int first_pixel(Int v) { return (v - kHalfPixel + (kSubpixelScale - 1)) >> kSubpixelBits; }
template <class Int> inline Int last_pixel(Int v) { return (v - kHalfPixel) >> kSubpixelBits; }

// What setup decides of a triangle from its three snapped corners (a, b, c), one per lane.
template <class Int>
struct SetupTerms {
    Int result;                // a SetupResult: Ok, or why the triangle is dropped
    Int area;                  // twice the signed area of (a, b, c), in that order
    MaskOf<Int> swap;          // area < 0: set up as (a, c, b), so that every area is > 0
    MaskOf<Int> front_facing;
    Int x0, x1, y0, y1;        // the pixels whose centres may be covered, clipped to the viewport
    MaskOf<Int> top_left[3];   // edge i (opposite set-up corner i) is top or left
};

template <class Int>
SetupTerms<Int> set_up_terms(Point<Int> a, Point<Int> b, Point<Int> c, const Viewport& vp, CullMode cull, FrontFace front) {
    SetupTerms<Int> s;
    // Lab 6's edge function gives the area, hence the winding.
    s.area = edge_function(a, b, c);
    // Cull only on an exactly zero fixed-point area: a triangle smaller than a pixel can still
    // cover a pixel centre, and dropping it would open holes in finely tessellated meshes.
    const MaskOf<Int> zero = s.area == 0;
    // With y pointing down, counter-clockwise in NDC has a negative area here.
    s.front_facing = front == FrontFace::CounterClockwise ? s.area < 0 : s.area > 0;
    const MaskOf<Int> back = cull == CullMode::Back ? !s.front_facing : MaskOf<Int>{};
    // The bounds are the same in either order of the corners.
    const Int none{}, right = none + (vp.width - 1), bottom = none + (vp.height - 1);
    using simd::max, simd::min;  // (type-generic: one value or lanes)
    s.x0 = max(first_pixel(min(min(a.x, b.x), c.x)), none), s.x1 = min(last_pixel(max(max(a.x, b.x), c.x)), right);
    s.y0 = max(first_pixel(min(min(a.y, b.y), c.y)), none), s.y1 = min(last_pixel(max(max(a.y, b.y), c.y)), bottom);
    const MaskOf<Int> outside = s.x0 > s.x1 || s.y0 > s.y1;
    s.result = zero ? none + static_cast<int>(SetupResult::ZeroArea)
               : back  ? none + static_cast<int>(SetupResult::BackFacing)
               : outside ? none + static_cast<int>(SetupResult::OutsideViewport)
                         : none + static_cast<int>(SetupResult::Ok);
    // One winding for every set-up triangle, area > 0: a negative one swaps corners 1 and 2.
    s.swap = s.area < 0;
    const Point<Int> p1{s.swap ? c.x : b.x, s.swap ? c.y : b.y}, p2{s.swap ? b.x : c.x, s.swap ? b.y : c.y};
    // The fill rule (D3D11 3.4.2.1) for this winding, lab 6's is_top_left: samples exactly on
    // an edge that is not top or left are outside. Edge i runs from corner i + 1 to corner i + 2.
    s.top_left[0] = is_top_left(p1, p2);
    s.top_left[1] = is_top_left(p2, a);
    s.top_left[2] = is_top_left(a, p1);
    return s;
}

// Writes the set-up triangle of one kept triangle, whose terms these are, from its window
// corners (a, b, c): every field but corners, draw and primitive. order[k] is the input corner
// that set-up corner k is.
inline void write_set_up(const SetupTerms<std::int64_t>& s, const WindowVertex& a, const WindowVertex& b, const WindowVertex& c,
                         SetupTriangle& t, int order[3]) {
    const WindowVertex* v[3] = {&a, s.swap ? &c : &b, s.swap ? &b : &c};
    order[0] = 0, order[1] = s.swap ? 2 : 1, order[2] = s.swap ? 1 : 2;
    t.area = s.swap ? -s.area : s.area;
    for (int i = 0; i < 3; ++i) {
        t.x[i] = v[i]->x;
        t.y[i] = v[i]->y;
        t.z[i] = v[i]->z;
        t.inv_w[i] = v[i]->inv_w;
    }
    // The tile loop applies the fill rule as a bias of -1 on an edge that is not top or left
    // (written out: GCC kept a loop, with its (i + 1) % 3 by multiplications).
    t.bias[0] = s.top_left[0] ? 0 : -1;
    t.bias[1] = s.top_left[1] ? 0 : -1;
    t.bias[2] = s.top_left[2] ? 0 : -1;
    t.front_facing = s.front_facing;
    // (Inside a viewport of at most kMaxViewport = 2^14 pixels a side: 16 bits hold them.)
    t.min_x = static_cast<std::int16_t>(s.x0), t.max_x = static_cast<std::int16_t>(s.x1);
    t.min_y = static_cast<std::int16_t>(s.y0), t.max_y = static_cast<std::int16_t>(s.y1);
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::raster
