#include "io/frame_pictures.hpp"

#include <cstdio>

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

template <class Img>
std::function<std::string(int, int)> value_of(const Img& img) {
    return [&img](int x, int y) { return text(img.at(x, y)); };
}

template <class Img>
std::function<void(const std::filesystem::path&)> exr_of(const Img& img) {
    return [&img](const std::filesystem::path& p) { write_exr(p, img); };
}

}  // namespace

std::vector<FramePicture> frame_pictures(const FrameResult& frame) {
    const FrameBuffers& b = frame.buffers;
    std::vector<FramePicture> out;
    if (b.albedo) out.push_back({"albedo", {}, [&] { return *b.albedo; }, value_of(*b.albedo), 4});
    if (b.normal)
        out.push_back({"normal", exr_of(*b.normal), [&] { return view_normal(*b.normal, b.position ? &*b.position : nullptr); }, value_of(*b.normal), 3});
    if (b.position) out.push_back({"position", exr_of(*b.position), [&] { return view_position(*b.position); }, value_of(*b.position), 4});
    if (b.depth) {
        const float background = frame.report.depth_mode == "reversed" ? 0.0f : 1.0f;
        out.push_back({"depth", exr_of(*b.depth), [&b, background] { return view_depth(*b.depth, background); }, value_of(*b.depth)});
    }
    if (b.ssao) out.push_back({"ssao", exr_of(*b.ssao), [&] { return view_scalar(*b.ssao); }, value_of(*b.ssao)});
    if (b.ssao_blur) out.push_back({"ssao_blur", exr_of(*b.ssao_blur), [&] { return view_scalar(*b.ssao_blur); }, value_of(*b.ssao_blur)});
    if (b.lighting) out.push_back({"lighting", exr_of(*b.lighting), [&] { return view_linear(*b.lighting); }, value_of(*b.lighting), 3});
    if (b.final) out.push_back({"final", {}, [&] { return *b.final; }, value_of(*b.final), 4});
    return out;
}

}  // namespace tessera::io
