#pragma once
// Stage 5: the composite. Exposure, a filmic tone map from linear HDR to [0, 1], and the sRGB
// encoding a display expects.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/vec.hpp"

namespace tessera::shaders {

struct CompositeUniforms {
    float exposure = 1.0f;
};

// The ACES filmic curve as fitted by Narkowicz (2015, "ACES Filmic Tone Mapping Curve"),
// applied per channel: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1].
template <class Float>
vec3<Float> tone_map_aces(vec3<Float> linear);

// The 8-bit sRGB codes (r, g, b, 255) shown for a linear HDR radiance.
template <class Float>
vec4<IntOf<Float>> composite_fragment(const vec3<Float>& hdr, const CompositeUniforms& u);

// The pass over a block of pixels, one (Float = float) or W at a time.
template <class Float>
void composite_block(const Block& block, const ImageRGB32F& hdr, const CompositeUniforms& u, ImageRGBA8& out);

// One pixel through the scalar instantiation, with glm types (tests, graders, the viewer).
inline glm::vec3 tone_map_aces(const glm::vec3& linear) { return tone_map_aces<float>(vec3<float>(linear)); }
inline glm::u8vec4 composite_fragment(const glm::vec3& hdr, const CompositeUniforms& u) {
    const vec4<std::int32_t> c = composite_fragment<float>(vec3<float>(hdr), u);
    return {c.x, c.y, c.z, c.w};
}

}  // namespace tessera::shaders
