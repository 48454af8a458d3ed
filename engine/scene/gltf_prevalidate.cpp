#include "scene/gltf_prevalidate.hpp"

#include <cctype>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace tessera::gltf {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& what) {
    throw InputError(path + ": " + field + ": " + what);
}

std::uint32_t le32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// The GLB container (glTF 2.0 spec 4.4): 12-byte header, then a JSON chunk, then an optional
// BIN chunk. Returns the JSON chunk.
std::string glb_json(const unsigned char* data, std::size_t size, const std::string& path) {
    if (size < 20) fail(path, "GLB header", std::to_string(size) + " bytes is too short for a header and a chunk");
    if (le32(data + 4) != 2) fail(path, "GLB header.version", std::to_string(le32(data + 4)) + ", expected 2");
    if (le32(data + 8) > size)
        fail(path, "GLB header.length", std::to_string(le32(data + 8)) + " exceeds the file's " + std::to_string(size) + " bytes");
    const std::uint32_t json_len = le32(data + 12);
    if (std::memcmp(data + 16, "JSON", 4) != 0) fail(path, "GLB chunk 0.chunkType", "the first chunk must be JSON");
    if (json_len > size - 20) fail(path, "GLB chunk 0.chunkLength", std::to_string(json_len) + " runs past the end of the file");
    const std::size_t bin_at = 20 + static_cast<std::size_t>(json_len);
    if (bin_at + 8 <= size) {
        const std::uint32_t bin_len = le32(data + bin_at);
        if (bin_len > size - bin_at - 8) fail(path, "GLB chunk 1.chunkLength", std::to_string(bin_len) + " runs past the end of the file");
    }
    return std::string(reinterpret_cast<const char*>(data + 20), json_len);
}

// URIs may be percent-encoded (RFC 3986): "my%20mesh.bin" names "my mesh.bin".
std::string percent_decode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

bool is_base64(const std::string& s) {
    std::size_t n = 0, pad = 0;
    for (char c : s) {
        if (c == '=') { ++pad; continue; }
        if (pad > 0 || !(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/')) return false;
        ++n;
    }
    return pad <= 2 && (n + pad) % 4 == 0;
}

void check_buffers(const json& doc, bool binary, const std::string& path, const std::string& base_dir) {
    if (!doc.contains("buffers") || !doc["buffers"].is_array()) return;
    for (std::size_t i = 0; i < doc["buffers"].size(); ++i) {
        const json& b = doc["buffers"][i];
        const std::string field = "buffers[" + std::to_string(i) + "].uri";
        if (!b.is_object()) continue;
        if (!b.contains("uri")) {
            if (!(binary && i == 0)) fail(path, field, "missing (only a GLB's first buffer may omit it)");
            continue;
        }
        if (!b["uri"].is_string()) fail(path, field, "must be a string");
        const std::string uri = b["uri"];
        if (uri.rfind("data:", 0) == 0) {
            const auto comma = uri.find(";base64,");
            if (comma == std::string::npos) fail(path, field, "a data URI must be base64 (';base64,')");
            const std::string payload = uri.substr(comma + 8);
            if (!is_base64(payload)) fail(path, field, "the data URI's base64 payload is malformed");
            const std::size_t pad = payload.size() - payload.find_last_not_of('=') - 1;
            const std::size_t decoded = payload.size() / 4 * 3 - std::min<std::size_t>(pad, 2);
            if (b.contains("byteLength") && b["byteLength"].is_number() && b["byteLength"].get<double>() > static_cast<double>(decoded))
                fail(path, "buffers[" + std::to_string(i) + "].byteLength",
                     b["byteLength"].dump() + " exceeds the " + std::to_string(decoded) + " bytes of its data URI");
        } else {
            std::error_code ec;
            const std::filesystem::path dir(base_dir);
            if (!std::filesystem::is_regular_file(dir / uri, ec) && !std::filesystem::is_regular_file(dir / percent_decode(uri), ec))
                fail(path, field, "'" + uri + "' not found next to the file");
        }
    }
}

void check_views_and_accessors(const json& doc, const std::string& path) {
    if (doc.contains("bufferViews") && doc["bufferViews"].is_array())
        for (std::size_t i = 0; i < doc["bufferViews"].size(); ++i) {
            const json& v = doc["bufferViews"][i];
            if (!v.is_object() || !v.contains("byteStride") || !v["byteStride"].is_number()) continue;
            const double s = v["byteStride"];
            if (!(s >= 4 && s <= 252) || static_cast<long>(s) % 4 != 0)
                fail(path, "bufferViews[" + std::to_string(i) + "].byteStride", v["byteStride"].dump() + " must be a multiple of 4 in [4, 252]");
        }
    if (doc.contains("accessors") && doc["accessors"].is_array())
        for (std::size_t i = 0; i < doc["accessors"].size(); ++i) {
            const json& a = doc["accessors"][i];
            if (!a.is_object() || !a.contains("componentType")) continue;
            const json& t = a["componentType"];
            const bool ok = t.is_number_integer() && (t == 5120 || t == 5121 || t == 5122 || t == 5123 || t == 5125 || t == 5126);
            if (!ok) fail(path, "accessors[" + std::to_string(i) + "].componentType", t.dump() + " is not a glTF component type");
        }
}

void check_primitives(const json& doc, const std::string& path) {
    if (!doc.contains("meshes") || !doc["meshes"].is_array()) return;
    const std::size_t accessors = doc.contains("accessors") && doc["accessors"].is_array() ? doc["accessors"].size() : 0;
    for (std::size_t m = 0; m < doc["meshes"].size(); ++m) {
        const json& mesh = doc["meshes"][m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
            const json& prim = mesh["primitives"][p];
            if (!prim.is_object() || !prim.contains("indices")) continue;
            const json& idx = prim["indices"];
            if (!idx.is_number_integer() || idx.get<long long>() < 0 || static_cast<std::size_t>(idx.get<long long>()) >= accessors)
                fail(path, "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].indices",
                     "accessor " + idx.dump() + " is out of range (the file has " + std::to_string(accessors) + " accessors)");
        }
    }
}

}  // namespace

void prevalidate(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir) {
    if (size == 0) throw InputError(path + ": the file is empty");
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string text = binary ? glb_json(data, size, path) : std::string(reinterpret_cast<const char*>(data), size);
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) return;  // tinygltf reports JSON syntax errors with line and column
    if (!doc.is_object()) throw InputError(path + ": the document is not a JSON object");
    check_buffers(doc, binary, path, base_dir);
    check_views_and_accessors(doc, path);
    check_primitives(doc, path);
}

}  // namespace tessera::gltf
