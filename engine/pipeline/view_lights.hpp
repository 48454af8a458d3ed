#pragma once
// The lights the deferred lighting pass shades with, as its shader takes them: one definition
// for the lighting pass, `tessera trace` and the path tracer, which must all see the same
// lights.
#include <glm/mat4x4.hpp>

#include "pipeline/frame.hpp"
#include "scene/scene.hpp"
#include "shaders_cpp/lighting.hpp"

namespace tessera {

// A KHR_lights_punctual light in the space `view` maps world space to (the identity keeps it
// in world space), its intensity converted to W/sr (or W/m^2) with kWattsPerLumen.
shaders::ViewLight to_view_light(const Light& light, const glm::dmat4& view);

// A scene without lights still needs to be seen: a directional "headlight" from above and
// behind the camera's right shoulder, 3 W/m^2, fixed in view space (docs/pipeline.md,
// "Default light").
shaders::ViewLight headlight();

// The lighting shader's uniforms for a frame: the scene's lights in view space (or the
// headlight), the ambient term and the camera's kind. The lighting pass and the trace use it.
shaders::LightingUniforms lighting_uniforms(const Scene& scene, const FrameCamera& camera, const RenderSettings& settings);

}  // namespace tessera
