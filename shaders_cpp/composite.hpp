#pragma once
// Stage 5: the composite. Exposure, a filmic tone map from linear HDR to [0, 1], and the sRGB
// encoding a display expects.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tessera::shaders {

struct CompositeUniforms {
    float exposure = 1.0f;
};

// The ACES filmic curve as fitted by Narkowicz (2015, "ACES Filmic Tone Mapping Curve"),
// applied per channel: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1].
glm::vec3 tone_map_aces(glm::vec3 linear);

glm::u8vec4 composite_fragment(const glm::vec3& hdr, const CompositeUniforms& u);

}  // namespace tessera::shaders
