#pragma once
// The GLB container (glTF 2.0 spec 4.4) for the corpus generators: a 12-byte header, the JSON
// chunk padded with spaces to 4 bytes, and the BIN chunk padded with zeros (left out when
// there is no binary data).
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::corpus {

inline std::string glb_container(std::string json_text, std::vector<std::uint8_t> bin) {
    while (json_text.size() % 4) json_text += ' ';
    while (bin.size() % 4) bin.push_back(0);
    std::string out;
    auto le32 = [&](std::size_t v) { for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xff); };
    out += "glTF";
    le32(2);
    le32(12 + 8 + json_text.size() + (bin.empty() ? 0 : 8 + bin.size()));
    le32(json_text.size());
    out += "JSON" + json_text;
    if (!bin.empty()) {
        le32(bin.size());
        out += std::string("BIN\0", 4);
        out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
    }
    return out;
}

}  // namespace tessera::corpus
