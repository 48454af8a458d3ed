#include "raster/coverage_rules.hpp"

#include <utility>

namespace tessera::raster {

template <class Int>
Int edge_function(Point<Int> a, Point<Int> b, Point<Int> p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

template <class Int>
MaskOf<Int> is_top_left(Point<Int> from, Point<Int> to) {
    const Int dx = to.x - from.x, dy = to.y - from.y;
    return dy < 0 || (dy == 0 && dx > 0);
}

template <class Int>
Coverage classify_coverage(Point<Int> v0, Point<Int> v1, Point<Int> v2, Point<Int> sample) {
    const Int area = edge_function(v0, v1, v2);
    if (area == 0) return Coverage::Degenerate;
    if (area < 0) std::swap(v1, v2);  // one winding, so "inside" is one sign
    const Point<Int> v[3] = {v0, v1, v2};
    bool tie = false;
    for (int i = 0; i < 3; ++i) {
        const Point<Int> from = v[(i + 1) % 3], to = v[(i + 2) % 3];
        const Int e = edge_function(from, to, sample);
        if (e < 0) return Coverage::Outside;
        // On the edge itself: inside only if the edge is top or left, so that of two
        // triangles sharing the edge exactly one covers the sample (no crack, no overlap).
        if (e == 0 && !is_top_left(from, to)) tie = true;
    }
    return tie ? Coverage::FillRuleTie : Coverage::Inside;
}

}  // namespace tessera::raster

#include "raster/coverage_rules_entry.inl"
