// Stage 4: deferred lighting, one source for one pixel (Float = float) and W pixels at a time.
// The lights are uniforms, the same for every lane, so branching on a light's type is a plain
// `if`; what differs between pixels (facing away, in or out of a cone) is a mask.
#include "shaders_cpp/lighting.hpp"

#include "shaders_cpp/brdf.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {
namespace {

// The closest a light is taken to be (1 mm): inverse-square falloff is infinite at d = 0.
constexpr float kMinLightDistance = 1e-3f;
constexpr float kMaxRadiance = 1e30f;

// KHR_lights_punctual's recommended range window: smooth to zero at `range`.
template <class Float>
Float range_window(Float d, float range) {
    const Float r = d / range;
    const Float w = clamp(1.0f - r * r * r * r, Float{} + 0.0f, Float{} + 1.0f);
    return w * w;
}

// The ambient term under glTF's BRDF: a sky of radiance k_a (1 + s/2), brighter above the
// horizon than below (hemisphere lighting), whose mean over the sphere is the lecture's k_a.
// Under a uniform sky every metal is a flat disc of its colour (the white furnace); a horizon
// is what a metal mirrors. The diffuse lobe sees the sky's irradiance, s = n.up; the specular
// lobe its radiance along the mirror direction r, blurred by roughness: s = r.up / alpha,
// clamped to [-1, 1], a sharp horizon for a mirror and n.up's gradient when fully rough.
template <class Float>
vec3<Float> sky(const BrdfMaterial<Float>& m, const vec3<Float>& n, const vec3<Float>& v, const LightingUniforms& u) {
    using vec3 = shaders::vec3<Float>;
    const BrdfTerms<Float> albedo = ambient_reflectance(m, dot(n, v));
    const vec3 up(u.up);
    const vec3 r = n * (2.0f * dot(n, v)) - v;
    const Float width = max(m.roughness * m.roughness, Float{} + 0.05f);
    const Float diffuse_sky = dot(n, up) * 0.5f + 1.0f;
    const Float specular_sky = clamp(dot(r, up) / width, Float{} - 1.0f, Float{} + 1.0f) * 0.5f + 1.0f;
    return vec3(u.ambient) * (albedo.diffuse * diffuse_sky + albedo.specular * specular_sky);
}

}  // namespace

template <class Float>
vec3<Float> lighting_fragment(const SurfaceInputs<Float>& in, const LightingUniforms& u, LightingTrace* trace) {
    using vec3 = shaders::vec3<Float>;
    const vec3 n = in.view_normal;
    // Towards the eye: the view-space origin, or +Z everywhere for an orthographic camera.
    const vec3 v = u.orthographic ? vec3(glm::vec3(0.0f, 0.0f, 1.0f)) : normalize(-in.view_position);
    // The ambient term: a constant, darkened where SSAO finds occlusion (AoApply::Ambient), or
    // left whole here when the AO darkens the whole result below (AoApply::All).
    const bool ao_on_all = u.ao_apply == AoApply::All;
    const bool gltf = u.brdf == BrdfModel::MetallicRoughness;
    const BrdfMaterial<Float> material{in.albedo, in.metallic, in.roughness};
    vec3 colour = (gltf ? sky(material, n, v, u) : vec3(u.ambient) * in.albedo) * (ao_on_all ? Float{} + 1.0f : in.ambient_occlusion);
    if constexpr (kScalar<Float>)
        if (trace) trace->v = v, trace->ambient = colour;
    for (const ViewLight& light : u.lights) {
        vec3 l;
        Float falloff = Float{} + 1.0f;  // irradiance at normal incidence = intensity x falloff
        if (light.type == ViewLight::Type::Directional) {
            l = -vec3(light.direction);
        } else {
            const vec3 to_light = vec3(light.position) - in.view_position;
            const Float d = max(length(to_light), Float{} + kMinLightDistance);
            l = to_light / d;
            falloff = (light.range > 0.0f ? range_window(d, light.range) : Float{} + 1.0f) / (d * d);
            if (light.type == ViewLight::Type::Spot) {
                const Float cd = dot(vec3(light.direction), -l);
                const Float t = clamp((cd - light.cos_outer) / std::max(light.cos_inner - light.cos_outer, 1e-4f), Float{} + 0.0f, Float{} + 1.0f);
                falloff = falloff * (t * t);
            }
        }
        const vec3 irradiance = vec3(light.intensity) * falloff;
        const Float n_dot_l = dot(n, l);
        const MaskOf<Float> lit = n_dot_l > 0.0f;  // the light is in front of the surface
        const vec3 h = normalize(l + v);
        vec3 diffuse, specular;  // the BRDF's two lobes, per steradian
        if (gltf) {
            const BrdfTerms<Float> f = brdf_metallic_roughness(material, n, l, v);
            diffuse = f.diffuse, specular = f.specular;
        } else {
            // Lambert (albedo / pi) plus energy-normalised Blinn-Phong, (s + 8) / (8 pi).
            const Float n_dot_h = max(dot(n, h), Float{} + 0.0f);
            const Float s = u.specular * (u.shininess + 8.0f) / (8.0f * kPi) * pow(n_dot_h, Float{} + u.shininess);
            diffuse = in.albedo / kPi, specular = vec3(s, s, s);
        }
        const vec3 reflected = (diffuse + specular) * irradiance * n_dot_l;
        const vec3 none(glm::vec3(0.0f));
        colour += select(lit, reflected, none);
        if constexpr (kScalar<Float>)
            if (trace)
                trace->lights.push_back({l, h, n_dot_l, falloff, irradiance, lit ? diffuse * irradiance * n_dot_l : none,
                                         lit ? specular * irradiance * n_dot_l : none});
    }
    colour += in.emissive;
    // The lecture's last step: multiply the final SSAO map into the final lighting result.
    if (ao_on_all) {
        if constexpr (kScalar<Float>)
            if (trace) trace->unoccluded = colour;
        colour = colour * in.ambient_occlusion;
    }
    // A light of absurd intensity must not turn into Inf (and NaN after tone mapping):
    // radiance is capped far above anything a display or an 8-bit file can show. Negative
    // values become 0; a NaN stays NaN, so the frame check finds the pixel that made it.
    const auto cap = [](Float c) { return select(c < 0.0f, Float{} + 0.0f, min(c, Float{} + kMaxRadiance)); };
    return {cap(colour.x), cap(colour.y), cap(colour.z)};
}
TESSERA_SCALAR_ONLY(template vec3<float> lighting_fragment<float>(const SurfaceInputs<float>&, const LightingUniforms&, LightingTrace*);)

}  // namespace tessera::shaders

#include "shaders_cpp/lighting_entry.inl"
