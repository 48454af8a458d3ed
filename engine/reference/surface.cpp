#include "reference/surface.hpp"

#include <glm/common.hpp>

#include "pipeline/pass_uniforms.hpp"
#include "shaders_cpp/gbuffer.hpp"

namespace tessera::reference {

Surface surface_at(const Scene& scene, const RayHit& hit) {
    static const Material kDefault{};  // as Scene::material_of
    const Material& m = hit.material < 0 ? kDefault : scene.materials[static_cast<std::size_t>(hit.material)];
    // The material's uniforms as the raster binds them, through each texture's own sampler.
    // The metallic-roughness texture is always bound: a scene the path tracer lights as
    // Lambertian (all rough dielectrics) has none.
    const shaders::GBufferUniforms u =
        material_uniforms(scene, RenderSettings{}, m, hit.has_uv, hit.has_tangent, shaders::BrdfModel::MetallicRoughness);
    shaders::GBufferFragmentInput in;
    in.varyings.view_position = hit.position;  // world space: the shader's arithmetic does not care which
    in.varyings.view_normal = hit.shading_normal;
    in.varyings.uv = hit.uv;
    in.varyings.color0 = hit.color0;
    in.varyings.view_tangent = hit.tangent;
    const shaders::GBufferFragmentOutput o = shaders::gbuffer_fragment(in, u);
    Surface s;
    s.albedo = glm::clamp(glm::vec3(o.albedo), glm::vec3(0.0f), glm::vec3(1.0f));  // as the 8-bit G-buffer keeps it
    s.emission = o.emissive;
    s.normal = o.view_normal;
    s.metallic = o.material.x, s.roughness = o.material.y;
    s.alpha = o.albedo.a;
    s.alpha_mode = m.alpha_mode;
    s.alpha_cutoff = m.alpha_cutoff;
    s.double_sided = m.double_sided;
    return s;
}

}  // namespace tessera::reference
