#pragma once
// Builds small glTF files in memory for loader tests: a binary blob, base64 data URIs, and
// nlohmann::json for the document, written to a temporary file.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tessera::test {

// Where tests write their input files (names are unique per test, so ctest -j is safe).
inline std::filesystem::path temp_file(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "tessera-tests";
    std::filesystem::create_directories(dir);
    return dir / name;
}

inline std::string base64(const std::vector<std::uint8_t>& data) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < data.size(); i += 3) {
        const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == data.size()) {
        const std::uint32_t v = data[i] << 16;
        out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == data.size()) {
        const std::uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

class GltfBuilder {
public:
    GltfBuilder() {
        doc["asset"] = {{"version", "2.0"}};
        doc["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
        doc["scene"] = 0;
    }

    template <class T>
    int view(const std::vector<T>& values) {
        while (blob.size() % 4) blob.push_back(0);
        const std::size_t offset = blob.size();
        blob.resize(offset + values.size() * sizeof(T));
        std::memcpy(blob.data() + offset, values.data(), values.size() * sizeof(T));
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
        return static_cast<int>(doc["bufferViews"].size()) - 1;
    }

    template <class T>
    int accessor(const std::vector<T>& values, int component_type, const std::string& type, std::size_t count,
                 bool normalized = false) {
        nlohmann::json a = {{"bufferView", view(values)}, {"componentType", component_type}, {"count", count}, {"type", type}};
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size()) - 1;
    }

    int positions(const std::vector<float>& xyz) { return accessor(xyz, 5126, "VEC3", xyz.size() / 3); }

    int mesh(nlohmann::json primitive) {
        doc["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
        return static_cast<int>(doc["meshes"].size()) - 1;
    }

    int node(nlohmann::json n, bool root = true) {
        doc["nodes"].push_back(n);
        const int i = static_cast<int>(doc["nodes"].size()) - 1;
        if (root) doc["scenes"][0]["nodes"].push_back(i);
        return i;
    }

    // A triangle in the z = 0 plane, indexed, and a node that shows it.
    int add_triangle_node(nlohmann::json extra = nlohmann::json::object()) {
        const int p = positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        const int i = accessor(std::vector<std::uint16_t>{0, 1, 2}, 5123, "SCALAR", 3);
        const int m = mesh({{"attributes", {{"POSITION", p}}}, {"indices", i}});
        extra["mesh"] = m;
        return node(extra);
    }

    std::string write(const std::string& name) {
        nlohmann::json d = doc;
        d["buffers"] = nlohmann::json::array(
            {{{"byteLength", blob.size()}, {"uri", "data:application/octet-stream;base64," + base64(blob)}}});
        const auto path = temp_file(name);
        std::ofstream(path) << d.dump();
        return path.string();
    }

    nlohmann::json doc;
    std::vector<std::uint8_t> blob;
};

inline std::string write_text(const std::string& name, const std::string& text) {
    const auto path = temp_file(name);
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

}  // namespace tessera::test

namespace tessera::test {

// CRC-32 (PNG) and Adler-32 (zlib), for writing a PNG without a library.
inline std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

// Byte by byte: GCC 12 warns falsely (-Wstringop-overflow) on vector<uint8_t>::insert of
// initializer lists.
inline void append(std::vector<std::uint8_t>& v, std::initializer_list<unsigned> bytes) {
    for (unsigned b : bytes) v.push_back(static_cast<std::uint8_t>(b));
}

// An 8-bit RGB PNG with uncompressed ("stored") deflate blocks.
inline std::vector<std::uint8_t> png_rgb(int w, int h, const std::vector<std::uint8_t>& rgb) {
    std::vector<std::uint8_t> raw;
    for (int y = 0; y < h; ++y) {
        raw.push_back(0);
        raw.insert(raw.end(), rgb.begin() + y * w * 3, rgb.begin() + (y + 1) * w * 3);
    }
    std::vector<std::uint8_t> z;
    const unsigned n = static_cast<std::uint16_t>(raw.size());  // small images only: one block
    append(z, {0x78, 0x01, 1, n & 0xff, n >> 8, ~n & 0xff, (~n >> 8) & 0xff});
    z.insert(z.end(), raw.begin(), raw.end());
    std::uint32_t a = 1, b = 0;
    for (auto v : raw) { a = (a + v) % 65521u; b = (b + a) % 65521u; }
    const std::uint32_t adler = (b << 16) | a;
    for (int s = 24; s >= 0; s -= 8) z.push_back(static_cast<std::uint8_t>(adler >> s));
    std::vector<std::uint8_t> out;
    append(out, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
    auto be32 = [&](std::vector<std::uint8_t>& v, std::uint32_t x) {
        for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
    };
    auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
        be32(out, static_cast<std::uint32_t>(data.size()));
        std::vector<std::uint8_t> td(type, type + 4);
        td.insert(td.end(), data.begin(), data.end());
        out.insert(out.end(), td.begin(), td.end());
        be32(out, crc32(td.data(), td.size()));
    };
    std::vector<std::uint8_t> ihdr;
    be32(ihdr, static_cast<std::uint32_t>(w));
    be32(ihdr, static_cast<std::uint32_t>(h));
    append(ihdr, {8, 2, 0, 0, 0});
    chunk("IHDR", ihdr);
    chunk("IDAT", z);
    chunk("IEND", {});
    return out;
}

inline std::string write_bytes(const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const auto path = temp_file(name);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                static_cast<std::streamsize>(bytes.size()));
    return path.string();
}

}  // namespace tessera::test
