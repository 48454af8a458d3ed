#include "shaders_cpp/blur.hpp"

namespace tessera::shaders {

float blur_box4(int x, int y, const ImageR32F& ao) {
    float sum = 0.0f;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) sum += ao.clamped(x + dx, y + dy);
    return sum / 16.0f;
}

}  // namespace tessera::shaders
