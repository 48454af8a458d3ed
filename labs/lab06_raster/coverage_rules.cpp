// Lab 6: rasterization rules for one sample. Edit this file only; see README.md in this folder.
#include "raster/coverage_rules.hpp"

#include <utility>

namespace tessera::raster {

std::int64_t edge_function(Fixed2 a, Fixed2 b, Fixed2 p) {
    // TODO 1: the 2D cross product (b - a) x (p - a) on the y-down screen:
    // (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x). Integers only: no rounding, no cracks.
    (void)a, (void)b, (void)p;
    return 0;
}

bool is_top_left(Fixed2 from, Fixed2 to) {
    // TODO 2: the top-left rule for a triangle with edge_function(v0, v1, v2) > 0: an edge is
    // "left" if it goes up the screen (dy < 0), "top" if it is horizontal and goes right.
    (void)from, (void)to;
    return true;
}

Coverage classify_coverage(Fixed2 v0, Fixed2 v1, Fixed2 v2, Fixed2 sample) {
    // TODO 3: a zero-area triangle covers nothing (Coverage::Degenerate).
    // TODO 4: make the winding one way round (swap v1 and v2 if edge_function(v0, v1, v2) < 0).
    // TODO 5: for each edge i (from v[i+1] to v[i+2], indices mod 3): a negative edge function
    // means Outside. A zero one means the sample is exactly on the edge: it belongs to this
    // triangle only if the edge is top or left; otherwise report Coverage::FillRuleTie.
    (void)v0, (void)v1, (void)v2, (void)sample;
    return Coverage::Inside;  // placeholder: every sample in the bounding box is covered
}

}  // namespace tessera::raster
