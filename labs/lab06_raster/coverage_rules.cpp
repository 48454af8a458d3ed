// Lab 6: rasterization rules for one sample. Edit this file only; see README.md in this folder.
#include "raster/coverage_rules.hpp"

#include <utility>

namespace tessera::raster {

std::int64_t edge_function(Fixed2 a, Fixed2 b, Fixed2 p) {
    // TODO 1: Pineda's edge function of the directed edge a -> b at p (README, "Background"):
    // zero when p is on the line through a and b, and of one sign on each side of it; for
    // p = the third vertex, twice the triangle's signed area. On the y-down screen it must be
    // positive for (0,0), (1,0), (0,1) (clockwise as seen on screen), and the grader checks
    // the sign. Exact: 16.8 fixed-point inputs, an integer result, nothing rounded.
    (void)a, (void)b, (void)p;
    return 0;
}

bool is_top_left(Fixed2 from, Fixed2 to) {
    // TODO 2: whether the directed edge from -> to is a top or a left edge of a triangle wound
    // so that edge_function(v0, v1, v2) > 0 (the top-left rule, Direct3D 11 functional spec
    // 3.4.2.1; README, "Background", says which directions those are on Tessera's y-down
    // screen). Of two triangles sharing an edge, exactly one may call it top-left.
    (void)from, (void)to;
    return true;
}

Coverage classify_coverage(Fixed2 v0, Fixed2 v1, Fixed2 v2, Fixed2 sample) {
    // TODO 3: a triangle of zero area covers nothing: Coverage::Degenerate.
    // TODO 4: the result must not depend on the winding: a triangle and its mirror-wound copy
    // cover the same samples. (is_top_left assumes the positive winding.)
    // TODO 5: Coverage::Inside when the sample is strictly inside all three edges, or on an
    // edge that the top-left rule gives to this triangle; Coverage::FillRuleTie when it is on
    // an edge the rule gives to the neighbour; Coverage::Outside otherwise. Edge i runs from
    // vertex i+1 to vertex i+2 (mod 3), the order setup.cpp and the grader use.
    (void)v0, (void)v1, (void)v2, (void)sample;
    return Coverage::Inside;  // placeholder: every sample in the bounding box is covered
}

}  // namespace tessera::raster
