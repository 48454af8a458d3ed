#pragma once
// The order in which the front end's threads take a frame's draws: by the window row of each
// draw's anchor, top to bottom. The tiles are cut into thread_count() contiguous slices of
// row-major tiles (ThreadPool), so thread k shades about the k-th band of rows; in this
// order thread k also shades the vertices of, finds the window vertices of and sets up the
// draws that band is likely to show, and the tiles read their triangles and corners from
// their own core's cache. On this machine's two vCPUs, whose caches are apart, a line another
// core wrote took 2.5-3x as long to read, and rewriting lines the other core had read (next
// frame's vertices and set-up triangles, in the same memory) 9x as long; in submission order
// the 1 M-triangle grid's spheres split left/right, the tiles top/bottom, and its G-buffer on
// 2 threads ran 1.08x as long (docs/performance.md, step 50).
//
// Only which thread does what follows this order: every draw's results, and the set-up
// list's blocks, stay where submission order puts them, so the image is the same bit for bit.
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"
#include "shaders_cpp/gbuffer.hpp"

namespace tessera {

// Every index of `draws`' uniforms once: in submission order where the draws are small, with
// fewer than half a front-end work item's triangles on average (raster::Rasterizer::
// kItemTriangles), since an item then packs several draws, which lie in any bands, and its
// thread would read the window vertices of draws that others made in this order (the 5 M-
// triangle scene's 15 625 draws of 320 triangles: 1.08x as long on 2 threads); else by the band of `bands` rows of tiles (top first) that
// holds each draw's anchor (its mesh's first vertex, in clip space by the draw's own
// matrices), those with none (no vertices, behind the eye, not finite) last; within a band in
// submission order, which keeps the set-up triangles of a tile's list near each other in
// memory (sorted by the anchor's exact row instead, the 1 M-triangle grid's G-buffer ran 1.05x
// as long on 1 thread).
std::vector<std::uint32_t> screen_order(const Scene& scene, const std::vector<shaders::GBufferUniforms>& draws, int bands);

}  // namespace tessera
