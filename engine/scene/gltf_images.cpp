#include "scene/gltf_images.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <tiny_gltf.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "scene/gltf_document.hpp"

namespace tessera::gltf {
namespace {

using Bytes = std::vector<unsigned char>;

// 8192 x 8192: past this a texture's linear RGBA floats alone would take over 1 GiB.
constexpr std::size_t kMaxImagePixels = std::size_t{1} << 26;

Bytes base64_decode(const std::string& s) {
    Bytes out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : s) {
        int v = -1;
        if (c >= 'A' && c <= 'Z') v = c - 'A';
        else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
        else if (c >= '0' && c <= '9') v = c - '0' + 52;
        else if (c == '+') v = 62;
        else if (c == '/') v = 63;
        if (v < 0) continue;  // padding
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
        }
    }
    return out;
}

// The file format from its first bytes (each format's signature), else from the media type
// or the URI's extension: OpenImageIO picks its reader by a file name.
std::string format_name(const Bytes& b, const std::string& mime, const std::string& uri) {
    auto starts = [&](const char* sig, std::size_t at = 0) {
        const std::size_t n = std::strlen(sig);
        return b.size() >= at + n && std::memcmp(b.data() + at, sig, n) == 0;
    };
    if (starts("\x89PNG")) return "png";
    if (starts("\xff\xd8\xff")) return "jpg";
    if (starts("RIFF") && starts("WEBP", 8)) return "webp";
    if (starts("GIF8")) return "gif";
    if (starts("BM")) return "bmp";
    if (starts("#?RADIANCE") || starts("#?RGBE")) return "hdr";
    if (starts("v/1\x01")) return "exr";
    if (const auto slash = mime.find('/'); slash != std::string::npos) return mime.substr(slash + 1);
    if (const auto dot = uri.rfind('.'); dot != std::string::npos) return uri.substr(dot + 1);
    return "unknown";
}

// OpenImageIO reading from memory. Alpha stays unassociated (glTF's base colour alpha is not
// premultiplied; OpenImageIO's PNG reader premultiplies unless told otherwise).
bool decode_bytes(const Bytes& bytes, const std::string& format, bool srgb, Texture& out, std::string& why,
                  const std::string& where) {
    const std::string name = "image." + format;
    OIIO::Filesystem::IOMemReader mem(const_cast<unsigned char*>(bytes.data()), bytes.size());
    // The reader is chosen by the name's extension, and checked against the bytes in `mem`.
    auto in = OIIO::ImageInput::create(name, false, nullptr, &mem);
    if (!in) {
        why = "OpenImageIO cannot decode it as " + format + " (" + OIIO::geterror() + ")";
        return false;
    }
    OIIO::ImageSpec config, spec;
    config.attribute("oiio:UnassociatedAlpha", 1);
    if (!in->set_ioproxy(&mem) || !in->open(name, spec, config)) {
        why = "OpenImageIO cannot decode it as " + format + ": " + in->geterror();
        return false;
    }
    const std::size_t w = static_cast<std::size_t>(std::max(spec.width, 0)), h = static_cast<std::size_t>(std::max(spec.height, 0));
    if (w == 0 || h == 0 || spec.nchannels < 1) {
        why = "it has no pixels";
        return false;
    }
    if (w * h > kMaxImagePixels)
        throw InputError(where + ": " + std::to_string(w) + " x " + std::to_string(h) + " pixels exceeds the limit of " +
                         std::to_string(kMaxImagePixels) + " (8192 x 8192)");
    const int comps = std::min(spec.nchannels, 4);
    const bool eight = spec.format == OIIO::TypeDesc::UINT8;
    std::vector<std::uint16_t> px(w * h * static_cast<std::size_t>(comps));
    std::vector<std::uint8_t> px8(eight ? px.size() : 0);
    const bool ok = eight ? in->read_image(0, 0, 0, comps, OIIO::TypeDesc::UINT8, px8.data())
                          : in->read_image(0, 0, 0, comps, OIIO::TypeDesc::UINT16, px.data());
    if (!ok) {
        why = "OpenImageIO cannot read its pixels: " + in->geterror();
        return false;
    }
    const auto c = static_cast<std::size_t>(comps);
    auto channel = [&](std::size_t i, std::size_t k) -> float {
        return eight ? static_cast<float>(px8[i * c + k]) / 255.0f : static_cast<float>(px[i * c + k]) / 65535.0f;
    };
    auto colour = [&](float v) { return srgb ? srgb_to_linear(v) : v; };
    out.width = static_cast<int>(w);
    out.height = static_cast<int>(h);
    out.texels.resize(w * h);
    for (std::size_t i = 0; i < w * h; ++i) {
        // Grey, grey + alpha, RGB, RGBA; alpha is linear in every case (glTF 2.0 spec 3.9.2).
        const float r = colour(channel(i, 0));
        const float g = c >= 3 ? colour(channel(i, 1)) : r;
        const float b = c >= 3 ? colour(channel(i, 2)) : r;
        const float a = c == 4 ? channel(i, 3) : (c == 2 ? channel(i, 1) : 1.0f);
        out.texels[i] = glm::vec4(r, g, b, a);
    }
    return true;
}

Bytes buffer_view_bytes(const ImageSources& src, int view, const std::string& where) {
    const auto& m = src.model;
    if (view < 0 || view >= static_cast<int>(m.bufferViews.size()))
        throw InputError(src.file + ": " + where + ".bufferView: index " + std::to_string(view) + " is out of range");
    const auto& v = m.bufferViews[static_cast<std::size_t>(view)];
    if (v.buffer < 0 || v.buffer >= static_cast<int>(m.buffers.size()))
        throw InputError(src.file + ": bufferViews[" + std::to_string(view) + "].buffer: index is out of range");
    const auto& data = m.buffers[static_cast<std::size_t>(v.buffer)].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
        throw InputError(src.file + ": bufferViews[" + std::to_string(view) + "].byteLength: runs past the end of buffers[" +
                         std::to_string(v.buffer) + "]");
    return Bytes(data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset),
                 data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset + v.byteLength));
}

}  // namespace

bool decode_image(const ImageSources& src, int index, bool srgb, Texture& out, std::string& why) {
    const std::string where = "images[" + std::to_string(index) + "]";
    if (index < 0 || index >= static_cast<int>(src.images.size()))
        throw InputError(src.file + ": " + where + ": image index is out of range (the file has " +
                         std::to_string(src.images.size()) + " images)");
    const nlohmann::json& img = src.images[static_cast<std::size_t>(index)];
    if (!img.is_object()) throw InputError(src.file + ": " + where + ": must be an object");
    const std::string mime = img.contains("mimeType") && img["mimeType"].is_string() ? img["mimeType"].get<std::string>() : "";
    Bytes bytes;
    std::string uri;
    if (img.contains("bufferView")) {
        if (!img["bufferView"].is_number_integer()) throw InputError(src.file + ": " + where + ".bufferView: must be an integer");
        bytes = buffer_view_bytes(src, img["bufferView"].get<int>(), where);
    } else if (img.contains("uri") && img["uri"].is_string()) {
        uri = img["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
            const auto comma = uri.find(',');
            if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
                throw InputError(src.file + ": " + where + ".uri: a data URI must be base64 (';base64,')");
            bytes = base64_decode(uri.substr(comma + 1));
            const auto semi = uri.find(';');
            return decode_bytes(bytes, format_name(bytes, uri.substr(5, semi - 5), ""), srgb, out, why, src.file + ": " + where);
        }
        if (is_remote_uri(uri)) {
            why = "'" + uri.substr(0, 80) + "' is remote, and remote URIs are not fetched";
            return false;
        }
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::path file = fs::path(src.base_dir) / uri;
        if (!fs::is_regular_file(file, ec)) file = fs::path(src.base_dir) / percent_decode(uri);
        if (!fs::is_regular_file(file, ec))
            throw InputError(src.file + ": " + where + ".uri: '" + uri + "' not found next to the file");
        std::ifstream f(file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    } else {
        throw InputError(src.file + ": " + where + ": has neither uri nor bufferView (glTF 2.0 requires one of them)");
    }
    return decode_bytes(bytes, format_name(bytes, mime, uri), srgb, out, why, src.file + ": " + where);
}

}  // namespace tessera::gltf
