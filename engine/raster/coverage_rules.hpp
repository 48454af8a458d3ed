#pragma once
// The coverage rules of one sample, written out plainly: the edge function and the top-left
// fill rule (D3D11 functional spec 3.4.2.1). The rasterizer's setup calls edge_function for
// each triangle's area (hence its winding) and is_top_left for each edge's bias, and the tile
// loop then steps the edge functions incrementally (tile_raster.hpp); classify_coverage
// explains one pixel (`tessera trace`). Lab 6 has students write this file: what they write
// is what the frame rasterizes with.
//
// The rules are written once over the coordinate type, as the shaders are over Float: Int is
// std::int64_t for one triangle (what a student steps through, and what classify_coverage,
// the grader and `--threads 0` run) or 64-bit lanes (simd::I64<W>), for setup of W triangles
// at once (raster/setup_batch.hpp). The same operators read the same in both: on lanes, a
// comparison gives a mask, -1 where true, and && and || combine masks lane by lane (GCC's and
// Clang's vector extensions).
#include <cstdint>

namespace tessera::raster {

// A point in window coordinates, 16.8 fixed point (fixed_point.hpp), y pointing down. The
// centre of pixel (px, py) is (256 px + 128, 256 py + 128). Point<Int> with lanes holds one
// point per lane.
template <class Int>
struct Point {
    Int x{}, y{};
};
using Fixed2 = Point<std::int64_t>;

// What a comparison of Int gives: bool for one triangle, a mask for lanes.
template <class Int> using MaskOf = decltype(Int{} < Int{});

// (b - a) x (p - a) in the y-down plane: (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x).
// Zero when p is on the line through a and b. For a triangle with edge_function(v0, v1, v2) > 0
// (clockwise as seen on the screen), it is >= 0 for points on the inner side of every edge.
// Exact: each factor is below 2^24 in magnitude, the result below 2^49.
template <class Int>
Int edge_function(Point<Int> a, Point<Int> b, Point<Int> p);

// For such a triangle: whether the edge from -> to is a top edge (horizontal, inner side
// below it) or a left edge (inner side to its right). On a y-down screen with this winding
// that is: it goes up (dy < 0), or it is horizontal and goes right (dy == 0 and dx > 0).
template <class Int>
MaskOf<Int> is_top_left(Point<Int> from, Point<Int> to);

enum class Coverage {
    Inside,        // strictly inside, or on an edge the fill rule gives to this triangle
    Outside,       // on the outer side of some edge
    FillRuleTie,   // exactly on an edge that is not top or left: the neighbour owns it
    Degenerate,    // zero area: covers nothing
};

// Whether `sample` is covered by the triangle (v0, v1, v2), given in either winding. One
// triangle and one sample (Int = std::int64_t): it answers with one Coverage.
template <class Int>
Coverage classify_coverage(Point<Int> v0, Point<Int> v1, Point<Int> v2, Point<Int> sample);

}  // namespace tessera::raster
