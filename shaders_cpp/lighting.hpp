#pragma once
// Stage 4: deferred lighting. Blinn-Phong per light, in view space, with inverse-square
// attenuation, plus an ambient term that the (blurred) AO darkens. Linear HDR out.
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tessera::shaders {

// Photometric to radiometric: KHR_lights_punctual gives candela (point, spot) and lux
// (directional); Tessera shades in W/sr and W/m^2 at the 555 nm luminous efficacy,
// 683 lm/W. So a 683 cd point light has radiant intensity 1 W/sr.
constexpr float kWattsPerLumen = 1.0f / 683.0f;

struct ViewLight {
    enum class Type { Point, Spot, Directional };
    Type type = Type::Point;
    glm::vec3 position{0.0f};   // view space
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // view space, where the light shines
    glm::vec3 intensity{1.0f};  // colour x radiometric intensity (W/sr, or W/m^2 if directional)
    float range = 0.0f;         // 0: infinite
    float cos_inner = 1.0f, cos_outer = 0.0f;  // spot cone
};

struct LightingUniforms {
    std::vector<ViewLight> lights;
    glm::vec3 ambient{0.3f};  // k_a: ambient radiance scale (the lecture's constant term)
    float shininess = 32.0f;  // Blinn-Phong exponent
    float specular = 0.04f;   // specular reflectance
};

struct LightingInputs {
    glm::vec3 view_position;
    glm::vec3 view_normal;
    glm::vec3 albedo;    // linear
    glm::vec3 emissive;
    float ambient_occlusion;  // blurred SSAO, 1 = unoccluded
};

glm::vec3 lighting_fragment(const LightingInputs& in, const LightingUniforms& u);

}  // namespace tessera::shaders
