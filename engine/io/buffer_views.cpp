#include "io/buffer_views.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "core/color.hpp"
#include "shaders_cpp/composite.hpp"

namespace tessera::io {

ImageRGBA8 view_normal(const ImageRGB32F& normal, const ImageRGBA32F* position) {
    ImageRGBA8 out(normal.width(), normal.height(), glm::u8vec4(0, 0, 0, 255));
    for (int y = 0; y < normal.height(); ++y)
        for (int x = 0; x < normal.width(); ++x) {
            if (position && position->at(x, y).w == 0.0f) continue;
            const glm::vec3 n = normal.at(x, y) * 0.5f + 0.5f;
            out.at(x, y) = {unorm8(n.x), unorm8(n.y), unorm8(n.z), 255};
        }
    return out;
}

ImageRGBA8 view_position(const ImageRGBA32F& position) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& p : position.texels())
        if (p.w != 0.0f) {
            lo = glm::min(lo, glm::vec3(p));
            hi = glm::max(hi, glm::vec3(p));
        }
    const glm::vec3 scale = 1.0f / glm::max(hi - lo, glm::vec3(1e-20f));
    ImageRGBA8 out(position.width(), position.height(), glm::u8vec4(0, 0, 0, 255));
    for (int y = 0; y < position.height(); ++y)
        for (int x = 0; x < position.width(); ++x) {
            const glm::vec4 p = position.at(x, y);
            if (p.w == 0.0f) continue;
            const glm::vec3 t = (glm::vec3(p) - lo) * scale;
            out.at(x, y) = {unorm8(t.x), unorm8(t.y), unorm8(t.z), 255};
        }
    return out;
}

ImageRGBA8 view_depth(const ImageR32F& depth, float background) {
    float lo = INFINITY, hi = -INFINITY;
    for (float d : depth.texels())
        if (d != background) {
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    const float scale = 1.0f / std::max(hi - lo, 1e-20f);
    ImageRGBA8 out(depth.width(), depth.height(), glm::u8vec4(255, 255, 255, 255));
    for (int y = 0; y < depth.height(); ++y)
        for (int x = 0; x < depth.width(); ++x) {
            const float d = depth.at(x, y);
            if (d == background) continue;
            const std::uint8_t g = unorm8((d - lo) * scale);
            out.at(x, y) = {g, g, g, 255};
        }
    return out;
}

ImageRGBA8 view_scalar(const ImageR32F& value) {
    ImageRGBA8 out(value.width(), value.height());
    for (int y = 0; y < value.height(); ++y)
        for (int x = 0; x < value.width(); ++x) {
            const std::uint8_t g = unorm8(value.at(x, y));
            out.at(x, y) = {g, g, g, 255};
        }
    return out;
}

ImageRGBA8 view_material(const ImageRG32F& material) {
    ImageRGBA8 out(material.width(), material.height());
    for (int y = 0; y < material.height(); ++y)
        for (int x = 0; x < material.width(); ++x) out.at(x, y) = {unorm8(material.at(x, y).x), unorm8(material.at(x, y).y), 0, 255};
    return out;
}

ImageRGBA8 view_linear(const ImageRGB32F& radiance) {
    ImageRGBA8 out(radiance.width(), radiance.height());
    for (int y = 0; y < radiance.height(); ++y)
        for (int x = 0; x < radiance.width(); ++x) {
            const glm::vec3 c = radiance.at(x, y);
            out.at(x, y) = {unorm8(linear_to_srgb(std::clamp(c.r, 0.0f, 1.0f))),
                            unorm8(linear_to_srgb(std::clamp(c.g, 0.0f, 1.0f))),
                            unorm8(linear_to_srgb(std::clamp(c.b, 0.0f, 1.0f))), 255};
        }
    return out;
}

ImageRGBA8 view_display(const ImageRGB32F& display) {
    ImageRGBA8 out(display.width(), display.height());
    for (int y = 0; y < display.height(); ++y)
        for (int x = 0; x < display.width(); ++x)
            out.at(x, y) = glm::u8vec4(glm::vec3(glm::clamp(display.at(x, y), 0.0f, 1.0f) * 255.0f + 0.5f), 255);
    return out;
}

ImageRGBA8 view_error(const ImageRGB32F& a, const ImageRGB32F& b) {
    ImageRGBA8 out(a.width(), a.height(), glm::u8vec4(0, 0, 0, 255));
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const glm::vec3 d = glm::abs(a.at(x, y) - b.at(x, y));
            const float t = std::fmin(std::fmax(std::fmax(d.x, d.y), d.z) * 8.0f, 3.0f);
            const glm::vec3 c(std::fmin(t, 1.0f), std::fmin(std::fmax(t - 1.0f, 0.0f), 1.0f), std::fmax(t - 2.0f, 0.0f));
            out.at(x, y) = glm::u8vec4(glm::vec3(c * 255.0f + 0.5f), 255);
        }
    return out;
}

ImageRGBA8 tone_mapped(const ImageRGB32F& radiance, float exposure) {
    ImageRGBA8 out(radiance.width(), radiance.height());
    const shaders::CompositeUniforms u{exposure};
    for (int y = 0; y < radiance.height(); ++y)
        for (int x = 0; x < radiance.width(); ++x) out.at(x, y) = shaders::composite_fragment(radiance.at(x, y), u);
    return out;
}

}  // namespace tessera::io
