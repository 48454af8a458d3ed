#include "shaders_cpp/composite.hpp"

#include <glm/common.hpp>

#include "core/color.hpp"

namespace tessera::shaders {

glm::vec3 tone_map_aces(glm::vec3 x) {
    // NaN and negative values map to 0, and anything past the curve's shoulder to its limit,
    // so a stray Inf in the HDR input cannot become NaN here (Inf / Inf).
    for (int c = 0; c < 3; ++c) x[c] = x[c] > 0.0f ? glm::min(x[c], 65504.0f) : 0.0f;
    const glm::vec3 mapped = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
    return glm::clamp(mapped, 0.0f, 1.0f);
}

glm::u8vec4 composite_fragment(const glm::vec3& hdr, const CompositeUniforms& u) {
    const glm::vec3 mapped = tone_map_aces(hdr * u.exposure);
    // The 8-bit sRGB code of each channel: unorm8(linear_to_srgb(c)), looked up (core/color.hpp).
    return {linear_to_srgb8(mapped.r), linear_to_srgb8(mapped.g), linear_to_srgb8(mapped.b), 255};
}

}  // namespace tessera::shaders
