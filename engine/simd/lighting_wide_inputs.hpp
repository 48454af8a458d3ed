#pragma once
// Fills the vectorised lighting's plain-array frame from the engine's images and the shader's
// uniforms. Kept apart from lighting_wide.hpp, which the per-ISA files include and which
// therefore names no GLM or engine type.
#include <vector>

#include "core/image.hpp"
#include "shaders_cpp/lighting.hpp"
#include "simd/lighting_wide.hpp"

namespace tessera::simd {

struct LightingImages {
    const ImageRGBA32F& position;
    const ImageRGB32F& normal;
    const ImageRGBA8& albedo;
    const ImageRGB32F* emissive;  // may be null
    const ImageR32F* ao;          // may be null (unoccluded)
    ImageRGB32F& out;
};

// `lights` receives the converted lights, which the returned frame points into.
LightingWideFrame lighting_wide_frame(const LightingImages& images, const shaders::LightingUniforms& u,
                                      std::vector<LightWide>& lights);

}  // namespace tessera::simd
