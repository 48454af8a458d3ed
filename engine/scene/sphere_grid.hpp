#pragma once
#include "scene/scene.hpp"

namespace tessera {

// The large-scene benchmark (built-in name "spheres_grid"): the Cornell box holding a grid of
// per_axis^3 instances of one UV sphere (`slices` around, `stacks` from pole to pole, the
// poles one vertex each: 2 slices (stacks - 1) triangles). The defaults are the grid of
// ../shared/tools/glref's spheres_grid.gltf, the llvmpipe benchmark's (the same cell centres in
// the same box, radius 0.35 of a cell: 24.01 mm): 512 spheres of 1984 triangles, 1 015 840
// triangles with the box. Its materials and light are the built-in box's. Generated in memory
// (nothing to download); the tests use smaller grids of the same build.
constexpr int kMaxSphereGridPerAxis = 64;
Scene make_sphere_grid(int per_axis = 8, int slices = 32, int stacks = 32);

}  // namespace tessera
