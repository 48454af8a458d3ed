#pragma once
// Every fragment that fell on one pixel, in draw order: which mesh and triangle, its
// barycentrics and depth, and whether it passed or why it was rejected (culled, fill-rule tie,
// depth). Part of `tessera trace` (pixel_trace.hpp).
#include <vector>

#include "debug/pixel_trace.hpp"
#include "pipeline/frame.hpp"

namespace tessera::debug {

// `final_depth` is the depth buffer's value at the pixel, which the winner must match.
std::vector<FragmentRecord> fragment_history(const Scene& scene, const RenderSettings& settings, const FrameCamera& camera,
                                             int x, int y, float final_depth);

}  // namespace tessera::debug
