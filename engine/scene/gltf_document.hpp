#pragma once
// What happens to a glTF file before tinygltf parses it.
// - Checks, for the faults tinygltf reports without saying where they are ("Invalid glTF
//   binary.", "Invalid `componentType`", "Failed to decode 'uri'"): the GLB header and chunks,
//   byte strides, component types, buffer URIs, primitive index references. Each failure is an
//   InputError naming the file and the JSON path (or GLB field).
// - Preparation, for what is valid glTF but which tinygltf 2.7 refuses: buffers without data
//   (no `uri` in a .gltf, or a remote URI) are kept as empty placeholders, so the file loads
//   and only a read of them fails; images are taken out and decoded by Tessera through
//   OpenImageIO (gltf_images.cpp), so WebP, data URIs of any media type and undecodable
//   images are handled per texture instead of failing the whole file.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tessera::gltf {

struct Document {
    std::vector<unsigned char> bytes;          // what tinygltf parses (the file itself if nothing changed)
    nlohmann::json images = nlohmann::json::array();  // the file's "images" array
    std::vector<std::string> absent_buffers;  // per buffer: "" if it has data, else why not
};

Document prepare(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir);

// "my%20mesh.bin" names "my mesh.bin" (RFC 3986 percent-encoding, glTF 2.0 spec 2.8).
std::string percent_decode(const std::string& uri);

// A URI with a scheme other than data: ("http://...", "https://...", "file:..."): the loader
// reads only data URIs and paths relative to the file.
bool is_remote_uri(const std::string& uri);

}  // namespace tessera::gltf
