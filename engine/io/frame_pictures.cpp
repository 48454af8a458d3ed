#include "io/frame_pictures.hpp"

#include <cstdio>
#include <type_traits>

#include "io/buffer_views.hpp"
#include "io/image_io.hpp"

namespace tessera::io {
namespace {

// Six significant digits, as `tessera trace` prints. (snprintf, not string concatenation:
// GCC 12 reports a false -Wrestrict on `"(" + std::string`, GCC bug 105329.)
std::string text(float v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6g", static_cast<double>(v));
    return s;
}
std::string text(const glm::vec2& v) {
    char s[64];
    std::snprintf(s, sizeof s, "(%.6g, %.6g)", static_cast<double>(v.x), static_cast<double>(v.y));
    return s;
}
std::string text(const glm::vec3& v) {
    char s[96];
    std::snprintf(s, sizeof s, "(%.6g, %.6g, %.6g)", static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z));
    return s;
}
std::string text(const glm::vec4& v) {
    char s[128];
    std::snprintf(s, sizeof s, "(%.6g, %.6g, %.6g, %.6g)", static_cast<double>(v.x), static_cast<double>(v.y),
                  static_cast<double>(v.z), static_cast<double>(v.w));
    return s;
}
std::string text(const glm::u8vec4& v) {
    char s[48];
    std::snprintf(s, sizeof s, "(%d, %d, %d, %d)", v.r, v.g, v.b, v.a);
    return s;
}

// An entry for `img`: its values as text, its raw values, and for a float buffer its data
// file when `exr`.
template <class Texel>
FramePicture entry(std::string name, const Image<Texel>& img, std::function<ImageRGBA8()> picture, bool exr) {
    FramePicture p;
    p.name = std::move(name);
    p.picture = std::move(picture);
    p.width = img.width(), p.height = img.height();
    p.value = [&img](int x, int y) { return text(img.at(x, y)); };
    if constexpr (std::is_same_v<Texel, glm::u8vec4>) {
        p.channels = 4;
        p.bytes = &img.data()->x;
    } else {
        p.channels = static_cast<int>(sizeof(Texel) / sizeof(float));
        p.floats = reinterpret_cast<const float*>(img.data());
        if (exr) p.write_data = [&img](const std::filesystem::path& path) { write_exr(path, img); };
    }
    return p;
}

}  // namespace

std::vector<FramePicture> frame_pictures(const FrameResult& frame) {
    const FrameBuffers& b = frame.buffers;
    std::vector<FramePicture> out;
    // The 8-bit buffers are their own pictures and have no data file.
    if (b.albedo) out.push_back(entry("albedo", *b.albedo, [&] { return *b.albedo; }, false));
    // Only for scenes with emissive materials: the emitted radiance, seen as lighting is.
    if (b.emissive) out.push_back(entry("emissive", *b.emissive, [&] { return view_linear(*b.emissive); }, true));
    // Only for scenes with occlusion textures: the baked AO, grey as the SSAO is.
    if (b.occlusion) out.push_back(entry("occlusion", *b.occlusion, [&] { return view_scalar(*b.occlusion); }, true));
    // Only for frames lit by glTF's BRDF: metallic as red, roughness as green.
    if (b.material) out.push_back(entry("material", *b.material, [&] { return view_material(*b.material); }, true));
    if (b.normal) out.push_back(entry("normal", *b.normal, [&] { return view_normal(*b.normal, b.position ? &*b.position : nullptr); }, true));
    if (b.position) out.push_back(entry("position", *b.position, [&] { return view_position(*b.position); }, true));
    if (b.depth) {
        const float background = frame.report.depth_mode == "reversed" ? 0.0f : 1.0f;
        out.push_back(entry("depth", *b.depth, [&b, background] { return view_depth(*b.depth, background); }, true));
        out.back().full_precision = true;
    }
    if (b.ssao) out.push_back(entry("ssao", *b.ssao, [&] { return view_scalar(*b.ssao); }, true));
    if (b.ssao_blur) out.push_back(entry("ssao_blur", *b.ssao_blur, [&] { return view_scalar(*b.ssao_blur); }, true));
    if (b.lighting) out.push_back(entry("lighting", *b.lighting, [&] { return view_linear(*b.lighting); }, true));
    if (b.final) out.push_back(entry("final", *b.final, [&] { return *b.final; }, false));
    return out;
}

}  // namespace tessera::io
