#include "raster/coverage_rules.hpp"

#include <utility>

namespace tessera::raster {

std::int64_t edge_function(Fixed2 a, Fixed2 b, Fixed2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

bool is_top_left(Fixed2 from, Fixed2 to) {
    const std::int64_t dx = to.x - from.x, dy = to.y - from.y;
    return dy < 0 || (dy == 0 && dx > 0);
}

Coverage classify_coverage(Fixed2 v0, Fixed2 v1, Fixed2 v2, Fixed2 sample) {
    const std::int64_t area = edge_function(v0, v1, v2);
    if (area == 0) return Coverage::Degenerate;
    if (area < 0) std::swap(v1, v2);  // one winding, so "inside" is one sign
    const Fixed2 v[3] = {v0, v1, v2};
    bool tie = false;
    for (int i = 0; i < 3; ++i) {
        const Fixed2 from = v[(i + 1) % 3], to = v[(i + 2) % 3];
        const std::int64_t e = edge_function(from, to, sample);
        if (e < 0) return Coverage::Outside;
        // On the edge itself: inside only if the edge is top or left, so that of two
        // triangles sharing the edge exactly one covers the sample (no crack, no overlap).
        if (e == 0 && !is_top_left(from, to)) tie = true;
    }
    return tie ? Coverage::FillRuleTie : Coverage::Inside;
}

}  // namespace tessera::raster
