#pragma once
#include <cstddef>
#include <string>

#include "scene/scene.hpp"

namespace tessera {

// Loads a .gltf or .glb file (glTF 2.0) through tinygltf. Throws InputError naming the file
// and the JSON path of the first bad field; recoverable oddities (a non-triangle primitive,
// an unknown optional extension) are warnings and the rest of the scene still loads.
Scene load_gltf(const std::string& path);

// The same from bytes in memory (a fuzzer's input): `path` names it in messages, `base_dir` is
// where external buffers and images are looked up.
Scene load_gltf_memory(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir);

// Larger files are refused before they are read (the loader keeps a whole file in memory).
constexpr std::size_t kMaxGltfFileBytes = std::size_t{2} << 30;

}  // namespace tessera
