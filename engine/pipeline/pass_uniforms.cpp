#include "pipeline/pass_uniforms.hpp"

#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

shaders::TextureBinding texture_binding(const Texture& tex, const RenderSettings& settings) {
    Sampler s = tex.sampler;
    switch (settings.texture_filter) {
        case TextureFilter::Nearest: s.mag_filter = s.min_filter = Filter::Nearest, s.mipmap = MipmapMode::None; break;
        case TextureFilter::Bilinear: s.mag_filter = s.min_filter = Filter::Linear, s.mipmap = MipmapMode::None; break;
        case TextureFilter::Trilinear: s.mag_filter = s.min_filter = Filter::Linear, s.mipmap = MipmapMode::Linear; break;
        case TextureFilter::Sampler: break;
    }
    s.max_anisotropy = settings.anisotropy;
    return {&tex, s};
}

shaders::BrdfModel frame_brdf(const Scene& scene, const RenderSettings& settings) {
    const bool gltf = settings.brdf == BrdfChoice::MetallicRoughness || (settings.brdf == BrdfChoice::Auto && scene.uses_metallic_roughness());
    return gltf ? shaders::BrdfModel::MetallicRoughness : shaders::BrdfModel::BlinnPhong;
}

shaders::GBufferUniforms material_uniforms(const Scene& scene, const RenderSettings& settings, const Material& mat, bool has_uv,
                                           bool has_tangents, shaders::BrdfModel brdf) {
    shaders::GBufferUniforms u;
    auto bind = [&](int texture) {
        return texture >= 0 && has_uv ? texture_binding(scene.textures[static_cast<std::size_t>(texture)], settings) : shaders::TextureBinding{};
    };
    u.base_color = mat.base_color;
    u.base_color_texture = bind(mat.base_color_texture);
    u.emissive = mat.emissive;
    u.emissive_texture = bind(mat.emissive_texture);
    u.occlusion_texture = bind(mat.occlusion_texture);
    u.occlusion_strength = mat.occlusion_strength;
    u.metallic = mat.metallic;
    u.roughness = mat.roughness;
    if (brdf == shaders::BrdfModel::MetallicRoughness) u.metallic_roughness_texture = bind(mat.metallic_roughness_texture);
    if (has_tangents) u.normal_texture = bind(mat.normal_texture);
    u.normal_scale = mat.normal_scale;
    u.double_sided = mat.double_sided;
    u.alpha_mask = mat.alpha_mode == AlphaMode::Mask;
    u.alpha_cutoff = mat.alpha_cutoff;
    return u;
}

shaders::GBufferUniforms gbuffer_draw_uniforms(const Scene& scene, const RenderSettings& settings, const FrameCamera& camera,
                                               const MeshInstance& inst, shaders::BrdfModel brdf) {
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(inst.mesh)];
    shaders::GBufferUniforms u = material_uniforms(scene, settings, scene.material_of(mesh), !mesh.uv0.empty(), !mesh.tangents.empty(), brdf);
    // Composed in double: for geometry 10^5 m from the origin seen from 1 m away, the two
    // large translations cancel exactly instead of leaving float rounding (~8 mm) behind.
    u.model_view = settings.camera_relative ? glm::mat4(camera.view_d * inst.world) : camera.view * glm::mat4(inst.world);
    u.normal_matrix = glm::inverseTranspose(glm::mat3(u.model_view));
    u.projection = camera.projection;
    u.handedness = glm::determinant(glm::mat3(u.model_view)) < 0.0f ? -1.0f : 1.0f;
    return u;
}

shaders::SsaoUniforms ssao_uniforms(const FrameBuffers& b, const FrameCamera& camera, const RenderSettings& s) {
    shaders::SsaoUniforms u;
    u.kernel = &*b.ssao_kernel;
    u.noise = &*b.ssao_noise;
    u.projection = camera.projection;
    u.radius = s.ssao.radius;
    u.bias = s.ssao.bias;
    u.center_offset = s.ssao.center_offset;
    return u;
}

shaders::BlurUniforms blur_uniforms(const RenderSettings& s) { return {s.blur == BlurMode::Bilateral, 0.5f * s.ssao.radius}; }

const char* lighting_ao_name(const RenderSettings& s) {
    if (!s.ssao.enabled) return nullptr;
    return s.blur == BlurMode::None ? "ssao" : "ssao_blur";
}

const ImageR32F* lighting_ao(const FrameBuffers& b, const RenderSettings& s) {
    const char* name = lighting_ao_name(s);
    if (name == nullptr) return nullptr;
    return std::string_view(name) == "ssao" ? &*b.ssao : &*b.ssao_blur;
}

shaders::LightingImages lighting_images(const FrameBuffers& b, const RenderSettings& s) {
    return {*b.position, *b.normal,       *b.albedo, b.emissive ? &*b.emissive : nullptr, lighting_ao(b, s), b.occlusion ? &*b.occlusion : nullptr,
            b.material ? &*b.material : nullptr};
}

}  // namespace tessera
