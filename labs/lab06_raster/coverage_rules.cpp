// Lab 6: rasterization rules for one sample. Edit this file only; see README.md in this folder.
// Int is std::int64_t for one triangle, or 64-bit lanes for several at once (README,
// "One source, two instantiations"): write each rule once, with operators, as for one value.
#include "raster/coverage_rules.hpp"

#include <utility>

namespace tessera::raster {

template <class Int>
Int edge_function(Point<Int> a, Point<Int> b, Point<Int> p) {
    // TODO 1: Pineda's edge function of the directed edge a -> b at p (README, "Background"):
    // zero when p is on the line through a and b, and of one sign on each side of it; for
    // p = the third vertex, twice the triangle's signed area. On the y-down screen it must be
    // positive for (0,0), (1,0), (0,1) (clockwise as seen on screen), and the grader checks
    // the sign. Exact: 16.8 fixed-point inputs, an integer result, nothing rounded.
    (void)a, (void)b, (void)p;
    return Int{};
}

template <class Int>
MaskOf<Int> is_top_left(Point<Int> from, Point<Int> to) {
    // TODO 2: whether the directed edge from -> to is a top or a left edge of a triangle wound
    // so that edge_function(v0, v1, v2) > 0 (the top-left rule, Direct3D 11 functional spec
    // 3.4.2.1; README, "Background", says which directions those are on Tessera's y-down
    // screen). Of two triangles sharing an edge, exactly one may call it top-left. Return a
    // comparison (or && and || of comparisons): on lanes that is one answer per lane.
    (void)from, (void)to;
    return Int{} == Int{};  // placeholder: true (in every lane)
}

template <class Int>
Coverage classify_coverage(Point<Int> v0, Point<Int> v1, Point<Int> v2, Point<Int> sample) {
    // (One triangle, one sample: Int is std::int64_t here, and an `if` tests one value.)
    // TODO 3: a triangle of zero area covers nothing: Coverage::Degenerate.
    // TODO 4: the result must not depend on the winding: a triangle and its mirror-wound copy
    // cover the same samples. (is_top_left assumes the positive winding.)
    // TODO 5: Coverage::Inside when the sample is strictly inside all three edges, or on an
    // edge that the top-left rule gives to this triangle; Coverage::FillRuleTie when it is on
    // an edge the rule gives to the neighbour; Coverage::Outside otherwise. Edge i runs from
    // vertex i+1 to vertex i+2 (mod 3), the order setup_terms.hpp and the grader use.
    (void)v0, (void)v1, (void)v2, (void)sample;
    return Coverage::Inside;  // placeholder: every sample in the bounding box is covered
}

}  // namespace tessera::raster

// Given: how the engine instantiates your rules, for one triangle and for lanes.
#include "raster/coverage_rules_entry.inl"
