#include "reference/surface.hpp"

#include <glm/common.hpp>

#include "shaders_cpp/texture.hpp"

namespace tessera::reference {

Surface surface_at(const Scene& scene, const RayHit& hit) {
    Surface s;
    static const Material kDefault{};  // glTF 3.9.6's default material, as Scene::material_of
    const Material& m = hit.material < 0 ? kDefault : scene.materials[static_cast<std::size_t>(hit.material)];
    // A texture applies only where the mesh has texture coordinates (as in the G-buffer pass).
    auto texture = [&](int index) -> const Texture* {
        return hit.has_uv && index >= 0 && static_cast<std::size_t>(index) < scene.textures.size()
                   ? &scene.textures[static_cast<std::size_t>(index)]
                   : nullptr;
    };
    glm::vec4 base = m.base_color;
    if (const Texture* t = texture(m.base_color_texture)) base *= shaders::texture(*t, hit.uv);
    base *= hit.color0;  // COLOR_0 multiplies the base colour (glTF 3.9.2), as in the G-buffer
    s.albedo = glm::clamp(glm::vec3(base), glm::vec3(0.0f), glm::vec3(1.0f));
    s.emission = m.emissive;
    if (const Texture* t = texture(m.emissive_texture)) s.emission *= glm::vec3(shaders::texture(*t, hit.uv));
    s.double_sided = m.double_sided;
    return s;
}

}  // namespace tessera::reference
