#include "pipeline/draw_uniforms.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

shaders::GBufferUniforms gbuffer_draw_uniforms(const Scene& scene, const RenderSettings& settings, const FrameCamera& camera,
                                               const MeshInstance& inst) {
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(inst.mesh)];
    const Material& mat = scene.material_of(mesh);
    shaders::GBufferUniforms u;
    // Composed in double: for geometry 10^5 m from the origin seen from 1 m away, the two
    // large translations cancel exactly instead of leaving float rounding (~8 mm) behind.
    u.model_view = settings.camera_relative ? glm::mat4(camera.view_d * glm::dmat4(inst.world)) : camera.view * inst.world;
    u.normal_matrix = glm::inverseTranspose(glm::mat3(u.model_view));
    u.projection = camera.projection;
    u.base_color = mat.base_color;
    if (mat.base_color_texture >= 0 && !mesh.uv0.empty())
        u.base_color_texture = &scene.textures[static_cast<std::size_t>(mat.base_color_texture)];
    u.emissive = mat.emissive;
    if (mat.emissive_texture >= 0 && !mesh.uv0.empty()) u.emissive_texture = &scene.textures[static_cast<std::size_t>(mat.emissive_texture)];
    u.double_sided = mat.double_sided;
    return u;
}

}  // namespace tessera
