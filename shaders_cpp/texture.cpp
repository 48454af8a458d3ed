#include "shaders_cpp/texture.hpp"

#include <cmath>

namespace tessera::shaders {
namespace {

// Texel index for integer coordinate i under a wrap mode (OpenGL 4.6 spec, 8.14.2).
int wrap(int i, int size, Wrap mode) {
    switch (mode) {
        case Wrap::ClampToEdge: return i < 0 ? 0 : (i >= size ? size - 1 : i);
        case Wrap::MirroredRepeat: {
            const int period = 2 * size;
            int m = i % period;
            if (m < 0) m += period;
            return m < size ? m : period - 1 - m;
        }
        default: {
            int m = i % size;
            return m < 0 ? m + size : m;
        }
    }
}

glm::vec4 fetch(const Texture& t, int x, int y) {
    x = wrap(x, t.width, t.wrap_s);
    y = wrap(y, t.height, t.wrap_t);
    return t.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(t.width) + static_cast<std::size_t>(x)];
}

// floor() of a texel coordinate as an int, safe for huge or NaN uv (they map to texel 0).
int floor_to_int(float v) {
    if (!(std::fabs(v) < 1.0e9f)) return 0;
    return static_cast<int>(std::floor(v));
}

}  // namespace

glm::vec4 texture(const Texture& tex, glm::vec2 uv) {
    // glTF: uv (0, 0) is the first texel of the first row of the image.
    const float u = uv.x * static_cast<float>(tex.width), v = uv.y * static_cast<float>(tex.height);
    if (tex.mag_filter == Filter::Nearest) return fetch(tex, floor_to_int(u), floor_to_int(v));
    const float fu = u - 0.5f, fv = v - 0.5f;
    const int x0 = floor_to_int(fu), y0 = floor_to_int(fv);
    const float tx = std::isfinite(fu) ? fu - std::floor(fu) : 0.0f, ty = std::isfinite(fv) ? fv - std::floor(fv) : 0.0f;
    const glm::vec4 top = (1.0f - tx) * fetch(tex, x0, y0) + tx * fetch(tex, x0 + 1, y0);
    const glm::vec4 bottom = (1.0f - tx) * fetch(tex, x0, y0 + 1) + tx * fetch(tex, x0 + 1, y0 + 1);
    return (1.0f - ty) * top + ty * bottom;
}

}  // namespace tessera::shaders
