#pragma once
// Stage 4: deferred lighting. Per light, in view space, with inverse-square attenuation, the
// lecture's Blinn-Phong or glTF's metallic-roughness BRDF (shaders_cpp/brdf.hpp), plus an
// ambient term; the (blurred) AO darkens the ambient term or, as the
// lecture's last step does, the whole result (AoApply). Linear HDR out.
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/image.hpp"
#include "shaders_cpp/ao_apply.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/vec.hpp"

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

// What reflects the light: the lecture's Lambert + normalised Blinn-Phong, or glTF's
// metallic-roughness BRDF (Appendix B) with each pixel's metallic and roughness. The frame
// picks one for every pixel (docs/pipeline.md, "Lighting").
enum class BrdfModel { BlinnPhong, MetallicRoughness };

struct LightingUniforms {
    std::vector<ViewLight> lights;
    glm::vec3 ambient{0.3f};  // k_a: ambient radiance scale (the lecture's constant term)
    glm::vec3 up{0.0f, 1.0f, 0.0f};  // world +Y in view space: where the glTF path's sky is brighter
    float shininess = 32.0f;  // Blinn-Phong exponent
    float specular = 0.04f;   // specular reflectance
    AoApply ao_apply = AoApply::Ambient;  // what the AO darkens
    BrdfModel brdf = BrdfModel::BlinnPhong;
    // An orthographic camera looks along -Z from everywhere: its view vector is +Z, not the
    // direction to the view-space origin.
    bool orthographic = false;
};

// One invocation's surface: one pixel (Float = float) or W pixels' values per component.
template <class Float>
struct SurfaceInputs {
    vec3<Float> view_position;
    vec3<Float> view_normal;
    vec3<Float> albedo;    // linear
    vec3<Float> emissive;
    Float ambient_occlusion;  // blurred SSAO and baked AO, combined (lighting_inputs); 1 = unoccluded
    Float metallic = Float{} + 0.0f;   // BrdfModel::MetallicRoughness only
    Float roughness = Float{} + 1.0f;
};

// Each light's terms for one pixel, as the shader computed them (tessera trace).
struct LightTerms {
    glm::vec3 l{0.0f}, h{0.0f};
    float n_dot_l = 0.0f, attenuation = 0.0f;
    glm::vec3 irradiance{0.0f}, diffuse{0.0f}, specular{0.0f};  // diffuse, specular: radiance added
};
struct LightingTrace {
    glm::vec3 v{0.0f}, ambient{0.0f};
    glm::vec3 unoccluded{0.0f};  // AoApply::All: the sum before the AO multiplies it
    std::vector<LightTerms> lights;
};

// Linear HDR radiance toward the eye. With a trace (one pixel only), each step is recorded.
template <class Float>
vec3<Float> lighting_fragment(const SurfaceInputs<Float>& in, const LightingUniforms& u, LightingTrace* trace);

// The G-buffer the pass reads.
struct LightingImages {
    const ImageRGBA32F& position;
    const ImageRGB32F& normal;
    const ImageRGBA8& albedo;         // 8-bit sRGB
    const ImageRGB32F* emissive;      // none: no emission in the scene
    const ImageR32F* ambient_occlusion;  // none: no SSAO
    const ImageR32F* occlusion;          // baked AO (occlusion textures); none: the scene has none
    const ImageRG32F* material;          // metallic, roughness; none: the frame lights with Blinn-Phong
};

// The surface at one invocation's pixels, and whether each is covered.
template <class Float>
SurfaceInputs<Float> lighting_inputs(const LightingImages& g, const Invocation<Float>& inv, MaskOf<Float>& covered);

// The pass over a block of pixels, one or W at a time; background pixels are black.
template <class Float>
void lighting_block(const Block& block, const LightingImages& g, const LightingUniforms& u, ImageRGB32F& out);

// One pixel through the scalar instantiation, with glm types (tests and graders).
struct LightingInputs {
    glm::vec3 view_position;
    glm::vec3 view_normal;
    glm::vec3 albedo;    // linear
    glm::vec3 emissive;
    float ambient_occlusion;
    float metallic = 0.0f, roughness = 1.0f;
};
inline glm::vec3 lighting_fragment(const LightingInputs& in, const LightingUniforms& u) {
    return lighting_fragment<float>({in.view_position, in.view_normal, in.albedo, in.emissive, in.ambient_occlusion, in.metallic, in.roughness},
                                    u, nullptr);
}

}  // namespace tessera::shaders
