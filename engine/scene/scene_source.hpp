#pragma once
#include <string>

#include "scene/scene.hpp"

namespace tessera {

// SCENE on the command line: a built-in name ("cornell", the Cornell box; "plane", the
// texture-filtering plane; "spheres_grid", the 1 M-triangle benchmark, or "spheres_grid:N",
// its box with N^3 spheres: 1984 N^3 + 32 triangles) or a .gltf / .glb path.
Scene load_scene(const std::string& name_or_path);

}  // namespace tessera
