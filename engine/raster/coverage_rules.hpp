#pragma once
// The coverage rules of one sample, written out plainly: the edge function and the top-left
// fill rule (D3D11 functional spec 3.4.2.1). The rasterizer's setup calls edge_function for
// each triangle's area (hence its winding) and is_top_left for each edge's bias, and the tile
// loop then steps the edge functions incrementally (tile_raster.hpp); classify_coverage
// explains one pixel (`tessera trace`). Lab 6 has students write this file: what they write
// is what the frame rasterizes with.
#include <cstdint>

namespace tessera::raster {

// A point in window coordinates, 16.8 fixed point (fixed_point.hpp), y pointing down. The
// centre of pixel (px, py) is (256 px + 128, 256 py + 128).
struct Fixed2 {
    std::int64_t x = 0, y = 0;
};

// (b - a) x (p - a) in the y-down plane: (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x).
// Zero when p is on the line through a and b. For a triangle with edge_function(v0, v1, v2) > 0
// (clockwise as seen on the screen), it is >= 0 for points on the inner side of every edge.
std::int64_t edge_function(Fixed2 a, Fixed2 b, Fixed2 p);

// For such a triangle: whether the edge from -> to is a top edge (horizontal, inner side
// below it) or a left edge (inner side to its right). On a y-down screen with this winding
// that is: it goes up (dy < 0), or it is horizontal and goes right (dy == 0 and dx > 0).
bool is_top_left(Fixed2 from, Fixed2 to);

enum class Coverage {
    Inside,        // strictly inside, or on an edge the fill rule gives to this triangle
    Outside,       // on the outer side of some edge
    FillRuleTie,   // exactly on an edge that is not top or left: the neighbour owns it
    Degenerate,    // zero area: covers nothing
};

// Whether `sample` is covered by the triangle (v0, v1, v2), given in either winding.
Coverage classify_coverage(Fixed2 v0, Fixed2 v1, Fixed2 v2, Fixed2 sample);

}  // namespace tessera::raster
