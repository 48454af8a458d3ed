#include "shaders_cpp/blur.hpp"

#include <cmath>

namespace tessera::shaders {

float blur_box4(int x, int y, const ImageR32F& ao) {
    float sum = 0.0f;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) sum += ao.clamped(x + dx, y + dy);
    return sum / 16.0f;
}

float blur_bilateral4(int x, int y, const ImageR32F& ao, const ImageRGBA32F& position, float sigma) {
    const glm::vec4 centre = position.at(x, y);
    if (centre.w == 0.0f) return ao.at(x, y);  // background: nothing to blur
    float sum = 0.0f, weights = 0.0f;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) {
            const glm::vec4 p = position.clamped(x + dx, y + dy);
            if (p.w == 0.0f) continue;
            const float d = (p.z - centre.z) / sigma;
            const float w = std::exp(-0.5f * d * d);
            sum += w * ao.clamped(x + dx, y + dy);
            weights += w;
        }
    // The tap at (x, y) is in the window (offsets -2..1 include 0), so weights >= 1.
    return sum / weights;
}

}  // namespace tessera::shaders
