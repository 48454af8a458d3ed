#pragma once
// glTF images, decoded by OpenImageIO from wherever the file keeps them: a data URI of any
// media type, a file next to the glTF (percent-decoded), or a bufferView with a mimeType
// (glTF 2.0 spec, "Images"). PNG, JPEG, WebP (EXT_texture_webp), BMP, GIF, TGA and the rest
// of what OpenImageIO reads; 8 and 16 bits per channel.
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace tinygltf {
class Model;
}

namespace tessera::gltf {

struct ImageSources {
    const nlohmann::json& images;   // the file's "images" (gltf_document.hpp takes them out)
    const tinygltf::Model& model;   // for bufferView images
    std::string file, base_dir;     // for messages; where relative URIs are looked up
};

// Decodes images[index] into out.width, out.height and out.texels (linear RGBA; RGB decoded
// from sRGB when `srgb`, alpha always linear). Returns false and says why when the image is
// there but cannot be decoded or fetched (a format OpenImageIO does not read, a remote URI):
// the caller leaves the texture out. A broken reference (a missing file, a bufferView out of
// range, neither uri nor bufferView) is an InputError naming the JSON path.
bool decode_image(const ImageSources& sources, int index, bool srgb, Texture& out, std::string& why);

}  // namespace tessera::gltf
