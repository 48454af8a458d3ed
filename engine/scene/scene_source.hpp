#pragma once
#include <string>

#include "scene/scene.hpp"

namespace tessera {

// SCENE on the command line: a built-in name ("cornell", the Cornell box; "plane", the
// texture-filtering plane) or a .gltf / .glb path.
Scene load_scene(const std::string& name_or_path);

}  // namespace tessera
