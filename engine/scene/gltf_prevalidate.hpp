#pragma once
// Checks made before tinygltf parses a file, for the faults tinygltf reports without saying
// where they are ("Invalid glTF binary.", "Invalid `componentType`", "Failed to decode 'uri'"):
// the GLB header and chunks, byte strides, component types, buffer URIs, primitive index
// references. Each failure is an InputError naming the file and the JSON path (or GLB field).
#include <cstddef>
#include <string>

namespace tessera::gltf {

void prevalidate(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir);

}  // namespace tessera::gltf
