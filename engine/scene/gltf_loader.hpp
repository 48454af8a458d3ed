#pragma once
#include <string>

#include "scene/scene.hpp"

namespace tessera {

// Loads a .gltf or .glb file (glTF 2.0) through tinygltf. Throws InputError naming the file
// and the JSON path of the first bad field; recoverable oddities (a non-triangle primitive,
// an unknown optional extension) are warnings and the rest of the scene still loads.
Scene load_gltf(const std::string& path);

}  // namespace tessera
