#include "scene/gltf_document.hpp"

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

bool is_base64(const std::string& s) {
    std::size_t n = 0, pad = 0;
    for (char c : s) {
        if (c == '=') { ++pad; continue; }
        if (pad > 0 || !(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/')) return false;
        ++n;
    }
    return pad <= 2 && (n + pad) % 4 == 0;
}

// Checks each buffer's URI; a buffer whose data Tessera cannot have (no uri in a .gltf, a
// remote URI) is valid glTF (an extension may supply it, or nothing reads it): it is recorded
// in `absent` and made a 4-byte placeholder for tinygltf, and reading it is an error.
void check_buffers(json& doc, bool binary, const std::string& path, const std::string& base_dir,
                   std::vector<std::string>& absent, bool& rewritten) {
    if (!doc.contains("buffers") || !doc["buffers"].is_array()) return;
    absent.assign(doc["buffers"].size(), "");
    for (std::size_t i = 0; i < doc["buffers"].size(); ++i) {
        json& b = doc["buffers"][i];
        const std::string field = "buffers[" + std::to_string(i) + "].uri";
        if (!b.is_object()) continue;
        if (!b.contains("uri")) {
            if (binary && i == 0) continue;  // the GLB's BIN chunk
            absent[i] = "it has no uri (in a .gltf, only an extension can supply its data)";
        } else {
            if (!b["uri"].is_string()) fail(path, field, "must be a string");
            const std::string uri = b["uri"];
            if (is_remote_uri(uri)) {
                absent[i] = "'" + uri.substr(0, 80) + "' is remote, and remote URIs are not fetched";
            } else if (uri.rfind("data:", 0) == 0) {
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
        if (absent[i].empty()) continue;
        warn(path + ": buffers[" + std::to_string(i) + "]: " + absent[i] + "; it is left empty, and reading it is an error");
        b["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        b["byteLength"] = 4;
        rewritten = true;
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

bool is_remote_uri(const std::string& uri) {
    // RFC 3986 3.1: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":"; one letter
    // before the colon is a Windows drive, not a scheme.
    const auto colon = uri.find(':');
    if (colon == std::string::npos || colon < 2 || uri.compare(0, 5, "data:") == 0) return false;
    if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
    for (std::size_t i = 1; i < colon; ++i) {
        const char c = uri[i];
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
    }
    return true;
}

Document prepare(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir) {
    if (size == 0) throw InputError(path + ": the file is empty");
    Document out;
    out.bytes.assign(data, data + size);
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string text = binary ? glb_json(data, size, path) : std::string(reinterpret_cast<const char*>(data), size);
    json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) return out;  // tinygltf reports JSON syntax errors with line and column
    if (!doc.is_object()) throw InputError(path + ": the document is not a JSON object");
    bool rewritten = false;
    check_buffers(doc, binary, path, base_dir, out.absent_buffers, rewritten);
    check_views_and_accessors(doc, path);
    check_primitives(doc, path);
    if (doc.contains("images")) {
        if (!doc["images"].is_array()) throw InputError(path + ": images: must be an array");
        out.images = doc["images"];
        doc["images"] = json::array();
        rewritten = true;
    }
    if (!rewritten) return out;
    const std::string dumped = doc.dump();
    if (!binary) {
        out.bytes.assign(dumped.begin(), dumped.end());
        return out;
    }
    // The GLB again (spec 4.4): header, the new JSON chunk padded with spaces to 4 bytes, and
    // everything after the old JSON chunk (the BIN chunk) as it was.
    std::string chunk = dumped;
    while (chunk.size() % 4) chunk += ' ';
    const std::size_t rest_at = 20 + static_cast<std::size_t>(le32(data + 12));
    const std::size_t rest = size - std::min(size, rest_at);
    const std::size_t total = 20 + chunk.size() + rest;
    if (total > 0xffffffffu) throw InputError(path + ": GLB header.length: the file is too large");
    std::vector<unsigned char> glb(data, data + 12);
    auto put32 = [&](std::size_t v) { for (int k = 0; k < 4; ++k) glb.push_back(static_cast<unsigned char>((v >> (8 * k)) & 0xff)); };
    glb.resize(8);
    put32(total);
    put32(chunk.size());
    for (char c : std::string("JSON")) glb.push_back(static_cast<unsigned char>(c));
    glb.insert(glb.end(), chunk.begin(), chunk.end());
    if (rest > 0) glb.insert(glb.end(), data + rest_at, data + size);
    out.bytes = std::move(glb);
    return out;
}

}  // namespace tessera::gltf
