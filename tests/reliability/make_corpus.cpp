// Writes the malformed-glTF corpus: every kind of damage the reliability issue lists, applied
// to the valid scenes in tests/scenes/ (and a GLB made from one of them). One file per case,
// and MANIFEST.tsv: "kind<TAB>file<TAB>what was done".
//   tessera_make_corpus SEED_DIR OUT_DIR
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glb.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

struct Corpus {
    fs::path dir;
    std::ofstream manifest;
    int count = 0;
    void add(const std::string& kind, const std::string& name, const std::string& bytes, const std::string& what) {
        const std::string file = kind + "__" + name;
        std::ofstream(dir / file, std::ios::binary) << bytes;
        manifest << kind << '\t' << file << '\t' << what << '\n';
        ++count;
    }
};

const std::string kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::vector<std::uint8_t> b64_decode(const std::string& s) {
    std::vector<std::uint8_t> out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : s) {
        const auto pos = kB64.find(c);
        if (pos == std::string::npos) continue;
        acc = (acc << 6) | static_cast<std::uint32_t>(pos);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xff));
        }
    }
    return out;
}

std::string b64_encode(const std::vector<std::uint8_t>& d) {
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < d.size(); i += 3) {
        const std::uint32_t v = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
        out += {kB64[v >> 18], kB64[(v >> 12) & 63], kB64[(v >> 6) & 63], kB64[v & 63]};
    }
    if (i + 1 == d.size()) out += {kB64[d[i] >> 2], kB64[(d[i] & 3) << 4], '=', '='};
    if (i + 2 == d.size())
        out += {kB64[d[i] >> 2], kB64[((d[i] & 3) << 4) | (d[i + 1] >> 4)], kB64[(d[i + 1] & 15) << 2], '='};
    return out;
}

const std::string kPrefix = "data:application/octet-stream;base64,";

std::vector<std::uint8_t> buffer_of(const json& g) { return b64_decode(g["buffers"][0]["uri"].get<std::string>().substr(kPrefix.size())); }
void set_buffer(json& g, const std::vector<std::uint8_t>& b) { g["buffers"][0]["uri"] = kPrefix + b64_encode(b); }

std::string make_glb(const json& g) {
    json d = g;
    d["buffers"][0].erase("uri");
    return tessera::corpus::glb_container(d.dump(), buffer_of(g));
}

void mutate_json(Corpus& c, const std::string& seed, const json& g) {
    auto variant = [&](const std::string& kind, const std::string& tag, const std::function<void(json&)>& f, const std::string& what) {
        json m = g;
        f(m);
        c.add(kind, seed + "_" + tag + ".gltf", m.dump(), what);
    };
    const std::size_t nviews = g["bufferViews"].size(), nacc = g["accessors"].size();
    for (std::size_t i = 0; i < nviews; ++i) {
        const std::string v = "bufferViews[" + std::to_string(i) + "]";
        variant("view_out_of_range", "v" + std::to_string(i) + "_offset", [&](json& m) { m["bufferViews"][i]["byteOffset"] = 1u << 30; }, v + ".byteOffset = 2^30");
        variant("view_out_of_range", "v" + std::to_string(i) + "_length", [&](json& m) { m["bufferViews"][i]["byteLength"] = 4000000000u; }, v + ".byteLength = 4e9");
        variant("view_out_of_range", "v" + std::to_string(i) + "_buffer", [&](json& m) { m["bufferViews"][i]["buffer"] = 7; }, v + ".buffer = 7");
        variant("view_out_of_range", "v" + std::to_string(i) + "_stride", [&](json& m) { m["bufferViews"][i]["byteStride"] = 3; }, v + ".byteStride = 3");
    }
    for (std::size_t i = 0; i < nacc; ++i) {
        const std::string a = "accessors[" + std::to_string(i) + "]";
        const auto count = g["accessors"][i]["count"].get<std::uint64_t>();
        variant("accessor_out_of_range", "a" + std::to_string(i) + "_count1", [&](json& m) { m["accessors"][i]["count"] = count + 1; }, a + ".count + 1");
        variant("accessor_out_of_range", "a" + std::to_string(i) + "_offset", [&](json& m) { m["accessors"][i]["byteOffset"] = 1u << 20; }, a + ".byteOffset = 2^20");
        variant("huge_count", "a" + std::to_string(i) + "_count", [&](json& m) { m["accessors"][i]["count"] = 2000000000u; }, a + ".count = 2e9");
        variant("huge_count", "a" + std::to_string(i) + "_zero_count", [&](json& m) { m["accessors"][i].erase("bufferView"); m["accessors"][i]["count"] = 1000000000u; }, a + ": no bufferView, count 1e9");
        variant("wrong_component_type", "a" + std::to_string(i) + "_ctype", [&](json& m) { m["accessors"][i]["componentType"] = 5125; }, a + ".componentType = UNSIGNED_INT");
        variant("wrong_component_type", "a" + std::to_string(i) + "_ctype_bad", [&](json& m) { m["accessors"][i]["componentType"] = 9999; }, a + ".componentType = 9999");
        variant("wrong_component_type", "a" + std::to_string(i) + "_type", [&](json& m) { m["accessors"][i]["type"] = "MAT4"; }, a + ".type = MAT4");
        variant("bad_sparse", "a" + std::to_string(i) + "_sparse", [&](json& m) {
            m["accessors"][i]["sparse"] = {{"count", count + 5}, {"indices", {{"bufferView", 0}, {"componentType", 5125}}}, {"values", {{"bufferView", 0}}}};
        }, a + ".sparse.count > count");
    }
    // Index values past the vertex count, written into the buffer itself.
    for (std::size_t i = 0; i < nacc; ++i) {
        if (g["accessors"][i]["type"] != "SCALAR" || g["accessors"][i]["componentType"] != 5123) continue;
        json m = g;
        auto buf = buffer_of(m);
        const auto& view = m["bufferViews"][m["accessors"][i]["bufferView"].get<std::size_t>()];
        const std::size_t off = view.value("byteOffset", 0u) + m["accessors"][i].value("byteOffset", 0u);
        if (off + 6 <= buf.size()) {
            buf[off + 4] = 0xff;
            buf[off + 5] = 0xfe;
        }
        set_buffer(m, buf);
        c.add("index_past_vertex_count", seed + "_a" + std::to_string(i) + ".gltf", m.dump(), "accessors[" + std::to_string(i) + "] element 2 = 65279");
    }
    const std::size_t nnodes = g["nodes"].size();
    variant("node_cycle", "self", [&](json& m) { m["nodes"][0]["children"] = {0}; }, "nodes[0].children = [0]");
    variant("node_cycle", "loop", [&](json& m) { m["nodes"][0]["children"] = {1}; m["nodes"][1]["children"] = {0}; }, "nodes[0] <-> nodes[1]");
    variant("node_cycle", "child_oob", [&](json& m) { m["nodes"][0]["children"] = {static_cast<int>(nnodes) + 3}; }, "nodes[0].children past the end");
    variant("node_cycle", "scene_oob", [&](json& m) { m["scenes"][0]["nodes"] = {-4, 99}; }, "scenes[0].nodes out of range");
    variant("node_cycle", "default_scene_oob", [&](json& m) { m["scene"] = 5; }, "scene = 5");
    for (std::size_t i = 0; i < std::min<std::size_t>(nnodes, 4); ++i) {
        const std::string n = "nodes[" + std::to_string(i) + "]";
        variant("nonfinite_transform", "n" + std::to_string(i) + "_matrix", [&](json& m) {
            m["nodes"][i].erase("translation"); m["nodes"][i].erase("rotation"); m["nodes"][i].erase("scale");
            m["nodes"][i]["matrix"] = {1e39, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        }, n + ".matrix with 1e39 (Inf in float)");
        variant("nonfinite_transform", "n" + std::to_string(i) + "_scale", [&](json& m) { m["nodes"][i].erase("matrix"); m["nodes"][i]["scale"] = {1e30, 1e30, 1e30}; }, n + ".scale = 1e30");
        variant("nonfinite_transform", "n" + std::to_string(i) + "_rot0", [&](json& m) { m["nodes"][i].erase("matrix"); m["nodes"][i]["rotation"] = {0, 0, 0, 0}; }, n + ".rotation = zero quaternion");
        variant("bad_reference", "n" + std::to_string(i) + "_mesh", [&](json& m) { m["nodes"][i]["mesh"] = 99; }, n + ".mesh = 99");
        variant("bad_reference", "n" + std::to_string(i) + "_camera", [&](json& m) { m["nodes"][i]["camera"] = 99; }, n + ".camera = 99");
        variant("bad_reference", "n" + std::to_string(i) + "_light", [&](json& m) { m["nodes"][i]["extensions"] = {{"KHR_lights_punctual", {{"light", 42}}}}; }, n + ": light 42");
    }
    for (std::size_t i = 0; i < g["meshes"].size(); ++i) {
        const std::string p = "meshes[" + std::to_string(i) + "].primitives[0]";
        for (int mode : {0, 1, 2, 3, 99})
            variant("unsupported_mode", "m" + std::to_string(i) + "_mode" + std::to_string(mode), [&](json& m) { m["meshes"][i]["primitives"][0]["mode"] = mode; }, p + ".mode = " + std::to_string(mode));
        variant("bad_reference", "m" + std::to_string(i) + "_material", [&](json& m) { m["meshes"][i]["primitives"][0]["material"] = 77; }, p + ".material = 77");
        variant("bad_reference", "m" + std::to_string(i) + "_noposition", [&](json& m) { m["meshes"][i]["primitives"][0]["attributes"].erase("POSITION"); }, p + ": no POSITION");
        variant("bad_reference", "m" + std::to_string(i) + "_indices", [&](json& m) { m["meshes"][i]["primitives"][0]["indices"] = 500; }, p + ".indices = 500");
    }
    variant("unsupported_extension", "required", [&](json& m) { m["extensionsRequired"] = {"KHR_draco_mesh_compression"}; m["extensionsUsed"] = {"KHR_draco_mesh_compression"}; }, "extensionsRequired: KHR_draco_mesh_compression");
    variant("unsupported_extension", "required_unknown", [&](json& m) { m["extensionsRequired"] = {"EXT_made_up"}; m["extensionsUsed"] = {"EXT_made_up"}; }, "extensionsRequired: EXT_made_up");
    variant("unsupported_extension", "used_only", [&](json& m) { m["extensionsUsed"] = {"EXT_made_up"}; }, "extensionsUsed only (optional): renders");
    if (g.contains("cameras")) {
        for (const char* field : {"yfov", "znear", "zfar", "xmag"}) {
            variant("bad_camera", std::string("c_") + field + "_zero", [&](json& m) {
                auto& cam = m["cameras"][0];
                const std::string type = cam["type"];
                cam[type][field] = 0.0;
            }, std::string("cameras[0].") + field + " = 0");
            variant("bad_camera", std::string("c_") + field + "_neg", [&](json& m) {
                auto& cam = m["cameras"][0];
                const std::string type = cam["type"];
                cam[type][field] = -1.0;
            }, std::string("cameras[0].") + field + " = -1");
        }
    }
    // Buffers: too short, bad base64, missing file.
    variant("buffer_too_short", "declared_longer", [&](json& m) { m["buffers"][0]["byteLength"] = buffer_of(g).size() + 1000; }, "buffers[0].byteLength > data");
    variant("buffer_too_short", "data_cut", [&](json& m) { auto b = buffer_of(g); b.resize(b.size() / 2); set_buffer(m, b); m["buffers"][0]["byteLength"] = b.size(); }, "half the data, byteLength matching");
    variant("buffer_too_short", "missing_file", [&](json& m) { m["buffers"][0]["uri"] = "no_such_buffer.bin"; }, "buffers[0].uri names a missing file");
    variant("buffer_too_short", "no_uri", [&](json& m) { m["buffers"][0].erase("uri"); }, "buffers[0] without uri in a .gltf");
    for (int k = 0; k < 4; ++k)
        variant("bad_base64", "b" + std::to_string(k), [&](json& m) {
            std::string uri = m["buffers"][0]["uri"];
            const std::size_t at = kPrefix.size() + (uri.size() - kPrefix.size()) * static_cast<std::size_t>(k + 1) / 5;
            uri.replace(at, 4, "!@#$");
            m["buffers"][0]["uri"] = uri;
        }, "non-base64 characters in buffers[0].uri");
    variant("bad_base64", "cut", [&](json& m) { std::string uri = m["buffers"][0]["uri"]; m["buffers"][0]["uri"] = uri.substr(0, uri.size() - 7); }, "base64 payload cut mid-quantum");
    if (g.contains("images")) {
        variant("bad_image", "missing", [&](json& m) { m["images"][0]["uri"] = "missing_texture.png"; }, "images[0].uri names a missing file");
        variant("bad_image", "garbage", [&](json& m) { m["images"][0]["uri"] = "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAAB"; }, "images[0]: truncated PNG");
        variant("bad_image", "not_image", [&](json& m) { m["images"][0]["uri"] = "data:image/png;base64,aGVsbG8gd29ybGQ="; }, "images[0]: not an image");
        variant("bad_image", "view_oob", [&](json& m) { m["images"][0] = {{"bufferView", 99}, {"mimeType", "image/png"}}; }, "images[0].bufferView = 99");
        variant("bad_image", "texture_source", [&](json& m) { m["textures"][0]["source"] = 9; }, "textures[0].source = 9");
        variant("bad_image", "sampler", [&](json& m) { m["textures"][0]["sampler"] = 9; }, "textures[0].sampler = 9");
        variant("bad_image", "material_texture", [&](json& m) { m["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 9; }, "baseColorTexture.index = 9");
    }
}

void damage_bytes(Corpus& c, const std::string& seed, const std::string& bytes, const std::string& ext) {
    for (int k = 1; k <= 12; ++k) {
        const std::size_t at = bytes.size() * static_cast<std::size_t>(k) / 13;
        c.add("truncated", seed + "_" + std::to_string(k) + ext, bytes.substr(0, at), "cut at " + std::to_string(at) + " of " + std::to_string(bytes.size()) + " bytes");
    }
    if (ext == ".gltf") {
        const char* junk[] = {"{", "}", "\"", ",", "]", "\x01"};
        for (int k = 0; k < 6; ++k) {
            std::string b = bytes;
            b[b.size() * static_cast<std::size_t>(k + 1) / 8] = junk[k][0];
            c.add("bad_json", seed + "_" + std::to_string(k) + ext, b, "one byte replaced by '" + std::string(junk[k]) + "'");
        }
        c.add("bad_json", seed + "_array" + ext, "[" + bytes + "]", "a JSON array, not an object");
        json v3 = json::parse(bytes);
        v3["asset"]["version"] = "3.0";
        c.add("bad_json", seed + "_version" + ext, v3.dump(), "asset.version 3.0");
    } else {
        std::string b = bytes;
        b[12] = static_cast<char>(0xff);  // JSON chunk length
        b[13] = static_cast<char>(0xff);
        c.add("bad_glb", seed + "_chunklen" + ext, b, "JSON chunk length 0xffff...");
        b = bytes;
        b[8] = static_cast<char>(0xff);  // total length
        b[9] = static_cast<char>(0xff);
        b[10] = static_cast<char>(0xff);
        c.add("bad_glb", seed + "_length" + ext, b, "header length 0x00ffffff");
        b = bytes;
        b[16] = 'X';  // chunk type
        c.add("bad_glb", seed + "_chunktype" + ext, b, "first chunk is not JSON");
        b = bytes;
        b[4] = 1;  // version
        c.add("bad_glb", seed + "_version" + ext, b, "GLB version 1");
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s SEED_DIR OUT_DIR\n", argv[0]);
        return 2;
    }
    Corpus c;
    c.dir = argv[2];
    fs::remove_all(c.dir);
    fs::create_directories(c.dir);
    c.manifest.open(c.dir / "MANIFEST.tsv");
    for (const char* seed : {"blocks", "textured_ortho"}) {
        const std::string text = read(fs::path(argv[1]) / (std::string(seed) + ".gltf"));
        const json g = json::parse(text);
        mutate_json(c, seed, g);
        damage_bytes(c, seed, text, ".gltf");
        damage_bytes(c, seed, make_glb(g), ".glb");
        c.add("valid", std::string(seed) + ".glb", make_glb(g), "the seed as GLB (must render)");
    }
    c.add("empty", "zero_bytes.gltf", "", "an empty file");
    c.add("empty", "zero_bytes.glb", "", "an empty .glb");
    c.add("empty", "random.glb", std::string("glTF\x02\0\0\0\x10\0\0\0garbage!", 20), "GLB magic then garbage");
    c.add("empty", "not_json.gltf", "this is not JSON at all", "plain text");
    std::printf("%d files in %s\n", c.count, argv[2]);
    return 0;
}
