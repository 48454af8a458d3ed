#pragma once
// One small valid glTF asset of the conformance corpus (make_valid_corpus.cpp): a document, its
// binary data, extra files (images, external buffers), and what loading and rendering it must
// give. The base of every case is the same scene: a 1 m quad in z = 0 facing +Z, seen from a
// perspective camera 2 m away, so a case that only changes how the same data is stored must
// cover exactly the base's pixels.
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include "../unit/gltf_builder.hpp"

namespace tessera::corpus {

using nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

// glTF component types (spec 3.6.2.2).
enum Component : int { kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126 };

// What the runner checks (tests/reliability/run_valid_corpus.cpp).
struct Expect {
    // same: the base asset's pixels exactly; some: > 0; none: 0; blended: none in the G-buffer,
    // but every pixel the base covers is lit (the blend pass drew it)
    std::string coverage = "same";
    std::string albedo;             // "r,g,b" (sRGB bytes, +-3) at the centre pixel, or empty
    std::string emissive;           // "r,g,b" (linear, +-0.01) at the centre pixel, or empty
    std::string warning;            // a substring stderr must contain; empty: no warning at all
};

struct Asset {
    json doc;
    Bytes blob;                           // buffers[0]
    std::map<std::string, Bytes> files;   // extra files next to the asset
    Expect expect;

    Asset() {
        doc["asset"] = {{"version", "2.0"}};
        doc["scenes"] = json::array({{{"nodes", json::array()}}});
        doc["scene"] = 0;
    }

    // Appends `bytes` to buffers[0] (aligned to 4) and makes a bufferView of them.
    int view(const Bytes& bytes, int stride = 0) {
        while (blob.size() % 4) blob.push_back(0);
        json v = {{"buffer", 0}, {"byteOffset", blob.size()}, {"byteLength", bytes.size()}};
        if (stride) v["byteStride"] = stride;
        blob.insert(blob.end(), bytes.begin(), bytes.end());
        doc["bufferViews"].push_back(v);
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }
    int accessor(json a) {
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size()) - 1;
    }
    int accessor(const Bytes& bytes, int component, const std::string& type, std::size_t count, bool normalized = false,
                 int stride = 0) {
        json a = {{"bufferView", view(bytes, stride)}, {"componentType", component}, {"count", count}, {"type", type}};
        if (normalized) a["normalized"] = true;
        return accessor(a);
    }
    int node(json n, bool root = true) {
        doc["nodes"].push_back(n);
        const int i = static_cast<int>(doc["nodes"].size()) - 1;
        if (root) doc["scenes"][0]["nodes"].push_back(i);
        return i;
    }
    int mesh(json primitives) {
        doc["meshes"].push_back({{"primitives", primitives}});
        return static_cast<int>(doc["meshes"].size()) - 1;
    }
    int push(const char* array, json item) {
        doc[array].push_back(item);
        return static_cast<int>(doc[array].size()) - 1;
    }
    // POSITION accessors must state min and max (spec 3.7.2.1); the quad's by default.
    int bounded(int accessor_index, json min = {-0.5, -0.5, 0}, json max = {0.5, 0.5, 0}) {
        doc["accessors"][static_cast<std::size_t>(accessor_index)]["min"] = min;
        doc["accessors"][static_cast<std::size_t>(accessor_index)]["max"] = max;
        return accessor_index;
    }
    void uses(const std::string& extension, bool required) {
        doc["extensionsUsed"].push_back(extension);
        if (required) doc["extensionsRequired"].push_back(extension);
    }
};

template <class T>
Bytes bytes_of(const std::vector<T>& values) {
    Bytes b(values.size() * sizeof(T));
    std::memcpy(b.data(), values.data(), b.size());
    return b;
}

// --- the base scene ----------------------------------------------------------------------

inline const std::vector<float> kQuad = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
inline const std::vector<float> kNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
inline const std::vector<std::uint16_t> kIndices = {0, 1, 2, 0, 2, 3};

inline int camera_node(Asset& a) {
    a.push("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 10}}}});
    return a.node({{"camera", static_cast<int>(a.doc["cameras"].size()) - 1}, {"translation", {0, 0, 2}}});
}

// The quad's primitive: POSITION, NORMAL and UNSIGNED_SHORT indices, all float, plus `extra`.
inline json quad_primitive(Asset& a, json extra = json::object()) {
    json p = {{"attributes", {{"POSITION", a.bounded(a.accessor(bytes_of(kQuad), kFloat, "VEC3", 4))}}}};
    p["attributes"]["NORMAL"] = a.accessor(bytes_of(kNormals), kFloat, "VEC3", 4);
    p["indices"] = a.accessor(bytes_of(kIndices), kUShort, "SCALAR", 6);
    for (auto& [k, v] : extra.items()) p[k] = v;
    return p;
}

inline Asset base() {
    Asset a;
    camera_node(a);
    a.node({{"mesh", a.mesh(json::array({quad_primitive(a)}))}});
    return a;
}

// A base scene whose quad uses `material` and has TEXCOORD_0 = `uv` at every vertex.
inline Asset textured(json material, glm::vec2 uv = {0.25f, 0.5f}) {
    Asset a;
    camera_node(a);
    const std::vector<float> uvs = {uv.x, uv.y, uv.x, uv.y, uv.x, uv.y, uv.x, uv.y};
    json p = quad_primitive(a, {{"material", a.push("materials", material)}});
    p["attributes"]["TEXCOORD_0"] = a.accessor(bytes_of(uvs), kFloat, "VEC2", 4);
    a.node({{"mesh", a.mesh(json::array({p}))}});
    return a;
}

// --- images ------------------------------------------------------------------------------

// A w x h image with `channels` of `bits` written by OpenImageIO as `format`; 2 x 1 "red | blue"
// by default, so a texture coordinate's u picks a colour: u < 0.5 red, u > 0.5 blue.
inline Bytes image_bytes(const std::string& format, int channels = 3, int bits = 8, bool split = true) {
    const int w = 2, h = 1;
    std::vector<std::uint16_t> px;
    for (int x = 0; x < w; ++x) {
        const bool blue = split && x == 1;
        const int rgba[4] = {blue ? 30 : 200, blue ? 60 : 100, blue ? 220 : 50, 255};
        const int grey[2] = {128, 255};
        for (int c = 0; c < channels; ++c) {
            const int v = channels <= 2 ? grey[c] : rgba[c];
            px.push_back(static_cast<std::uint16_t>(bits == 16 ? v * 257 : v));
        }
    }
    const std::filesystem::path tmp =
        std::filesystem::temp_directory_path() / ("tessera-corpus-" + std::to_string(::getpid()) + "." + format);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw std::runtime_error("no OpenImageIO writer for " + format);
    OIIO::ImageSpec spec(w, h, channels, bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    if (format == "jpg") spec.attribute("Compression", "jpeg:100");
    std::vector<std::uint8_t> px8(px.begin(), px.end());
    out->open(tmp.string(), spec);
    out->write_image(bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8,
                     bits == 16 ? static_cast<const void*>(px.data()) : static_cast<const void*>(px8.data()));
    out->close();
    std::ifstream f(tmp, std::ios::binary);
    Bytes b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::filesystem::remove(tmp);
    return b;
}

inline std::string data_uri(const std::string& mime, const Bytes& b) { return "data:" + mime + ";base64," + tessera::test::base64(b); }

// A texture of `image` (an images[] entry) with an optional sampler; returns its index.
inline int texture(Asset& a, json image, json sampler = nullptr, json tex = json::object()) {
    tex["source"] = a.push("images", image);
    if (!sampler.is_null()) tex["sampler"] = a.push("samplers", sampler);
    return a.push("textures", tex);
}

inline json base_colour(int tex, json info = json::object()) {
    info["index"] = tex;
    return {{"pbrMetallicRoughness", {{"baseColorTexture", info}}}};
}

inline const char* kRed = "200,100,50";
inline const char* kBlue = "30,60,220";

// Where each case goes: a name (the file's, without extension), the rule it exercises, the
// asset, and whether to write it as GLB.
using Add = std::function<void(const std::string& name, const std::string& rule, Asset asset, bool glb)>;

void geometry_cases(const Add& add);
void material_cases(const Add& add);
void structure_cases(const Add& add);

}  // namespace tessera::corpus
