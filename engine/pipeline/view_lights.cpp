#include "pipeline/view_lights.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "pipeline/pass_uniforms.hpp"

namespace tessera {

// In double, like the model-view: a light 1e5 m from the origin lands where its geometry does.
shaders::ViewLight to_view_light(const Light& l, const glm::dmat4& view) {
    shaders::ViewLight v;
    v.type = l.type == Light::Type::Directional ? shaders::ViewLight::Type::Directional
             : l.type == Light::Type::Spot      ? shaders::ViewLight::Type::Spot
                                                : shaders::ViewLight::Type::Point;
    v.position = glm::vec3(view * glm::dvec4(l.position, 1.0));
    v.direction = glm::vec3(glm::normalize(glm::dmat3(view) * glm::dvec3(l.direction)));
    v.intensity = l.color * l.intensity * shaders::kWattsPerLumen;
    v.range = l.range;
    v.cos_inner = std::cos(l.inner_cone);
    v.cos_outer = std::cos(l.outer_cone);
    return v;
}

shaders::ViewLight headlight() {
    shaders::ViewLight v;
    v.type = shaders::ViewLight::Type::Directional;
    v.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
    v.intensity = glm::vec3(3.0f);
    return v;
}

shaders::LightingUniforms lighting_uniforms(const Scene& scene, const FrameCamera& camera, const RenderSettings& settings) {
    shaders::LightingUniforms u;
    for (const Light& l : scene.lights) u.lights.push_back(to_view_light(l, camera.view_d));
    if (u.lights.empty()) u.lights.push_back(headlight());
    u.ambient = glm::vec3(settings.ambient);
    u.ao_apply = settings.ao_apply;
    u.brdf = frame_brdf(scene, settings);
    u.up = glm::normalize(glm::vec3(glm::dmat3(camera.view_d) * glm::dvec3(0.0, 1.0, 0.0)));
    // An orthographic projection has w = 1 everywhere (no -z in its last row).
    u.orthographic = camera.projection[2][3] == 0.0f && camera.projection[3][3] == 1.0f;
    return u;
}

}  // namespace tessera
