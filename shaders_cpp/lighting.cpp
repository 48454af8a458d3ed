#include "shaders_cpp/lighting.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::shaders {
namespace {

constexpr float kPi = 3.14159265358979f;
// The closest a light is taken to be (1 mm): inverse-square falloff is infinite at d = 0.
constexpr float kMinLightDistance = 1e-3f;
constexpr float kMaxRadiance = 1e30f;

// KHR_lights_punctual's recommended range window: smooth to zero at `range`.
float range_window(float d, float range) {
    if (range <= 0.0f) return 1.0f;
    const float r = d / range;
    const float w = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    return w * w;
}

}  // namespace

glm::vec3 lighting_fragment(const LightingInputs& in, const LightingUniforms& u) {
    const glm::vec3 n = in.view_normal;
    const glm::vec3 v = glm::normalize(-in.view_position);  // towards the eye at the origin
    // The lecture's ambient term: a constant, darkened where SSAO finds occlusion.
    glm::vec3 colour = u.ambient * in.albedo * in.ambient_occlusion;
    for (const ViewLight& light : u.lights) {
        glm::vec3 l;
        glm::vec3 irradiance;  // at normal incidence
        if (light.type == ViewLight::Type::Directional) {
            l = -light.direction;
            irradiance = light.intensity;
        } else {
            const glm::vec3 to_light = light.position - in.view_position;
            const float d = std::max(glm::length(to_light), kMinLightDistance);
            l = to_light / d;
            float falloff = range_window(d, light.range) / (d * d);
            if (light.type == ViewLight::Type::Spot) {
                const float cd = glm::dot(light.direction, -l);
                const float t = std::clamp((cd - light.cos_outer) / std::max(light.cos_inner - light.cos_outer, 1e-4f), 0.0f, 1.0f);
                falloff *= t * t;
            }
            irradiance = light.intensity * falloff;
        }
        const float n_dot_l = glm::dot(n, l);
        if (!(n_dot_l > 0.0f)) continue;
        const glm::vec3 h = glm::normalize(l + v);
        const float n_dot_h = std::max(glm::dot(n, h), 0.0f);
        // Lambert (albedo / pi) plus energy-normalised Blinn-Phong, (s + 8) / (8 pi).
        const glm::vec3 diffuse = in.albedo / kPi;
        const float specular = u.specular * (u.shininess + 8.0f) / (8.0f * kPi) * std::pow(n_dot_h, u.shininess);
        colour += (diffuse + glm::vec3(specular)) * irradiance * n_dot_l;
    }
    colour += in.emissive;
    // A light of absurd intensity must not turn into Inf (and NaN after tone mapping):
    // radiance is capped far above anything a display or an 8-bit file can show.
    for (int c = 0; c < 3; ++c) colour[c] = colour[c] > 0.0f ? std::min(colour[c], kMaxRadiance) : 0.0f;
    return colour;
}

}  // namespace tessera::shaders
