// Lab 5: deferred lighting. Edit this file only; see README.md in this folder.
#include "shaders_cpp/lighting.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::shaders {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kMinLightDistance = 1e-3f;  // inverse-square falloff is infinite at d = 0
constexpr float kMaxRadiance = 1e30f;

// Given: KHR_lights_punctual's recommended range window, smooth to zero at `range`.
float range_window(float d, float range) {
    if (range <= 0.0f) return 1.0f;
    const float r = d / range;
    const float w = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    return w * w;
}

}  // namespace

glm::vec3 lighting_fragment(const LightingInputs& in, const LightingUniforms& u) {
    // TODO 1: the ambient term, darkened by the (blurred) AO: ambient x albedo x AO.
    glm::vec3 colour = in.albedo;  // placeholder: the unlit albedo
    for (const ViewLight& light : u.lights) {
        // TODO 2: the direction l towards the light and the irradiance at normal incidence:
        //   directional: l = -light.direction, irradiance = light.intensity;
        //   point/spot: l = normalize(light.position - P), irradiance = intensity x
        //     range_window(d, range) / d^2 with d at least kMinLightDistance; a spot light
        //     also fades from cos_inner to cos_outer: t = clamp((dot(direction, -l) - cos_outer)
        //     / (cos_inner - cos_outer), 0, 1), times t^2.
        // TODO 3: no light from behind the surface (n . l <= 0). Otherwise add
        //   (albedo / pi + specular) x irradiance x (n . l), with the energy-normalised
        //   Blinn-Phong specular u.specular x (s + 8) / (8 pi) x (n . h)^s, h = normalize(l + v),
        //   v = normalize(-P), s = u.shininess.
        (void)light, (void)range_window, (void)kPi, (void)kMinLightDistance;
    }
    // TODO 4: add the emission.
    // Given: no Inf or NaN reaches the tone map.
    for (int c = 0; c < 3; ++c) colour[c] = colour[c] > 0.0f ? std::min(colour[c], kMaxRadiance) : 0.0f;
    return colour;
}

}  // namespace tessera::shaders
