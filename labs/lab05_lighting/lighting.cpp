// Lab 5: deferred lighting. Edit this file only; see README.md in this folder.
//
// `Float` is float for one pixel (what you step through) and a vector of W pixels' values when
// tessera render runs fast: the same code for both. The lights are the same for every pixel,
// so `if (light.type == ...)` is fine; what differs per pixel (is the light in front of the
// surface?) is a mask: compute the term and keep it per lane with select(mask, a, b).
#include "shaders_cpp/lighting.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {
namespace {

constexpr float kMinLightDistance = 1e-3f;  // inverse-square falloff is infinite at d = 0
constexpr float kMaxRadiance = 1e30f;

// Given: KHR_lights_punctual's recommended range window, smooth to zero at `range` (> 0).
template <class Float>
Float range_window(Float d, float range) {
    const Float r = d / range;
    const Float w = clamp(1.0f - r * r * r * r, Float{} + 0.0f, Float{} + 1.0f);
    return w * w;
}

}  // namespace

template <class Float>
vec3<Float> lighting_fragment(const SurfaceInputs<Float>& in, const LightingUniforms& u, LightingTrace* trace) {
    using vec3 = shaders::vec3<Float>;
    // TODO 1: the ambient term, radiance k_a (u.ambient) from a uniform sky, reflected by the
    // albedo. Under u.ao_apply == AoApply::Ambient the AO darkens it, and only it (README,
    // "Where the AO goes"); under AoApply::All it stays whole here (TODO 5 darkens everything).
    vec3 colour = in.albedo;  // placeholder: the unlit albedo
    for (const ViewLight& light : u.lights) {
        // TODO 2: the unit direction towards the light, and the irradiance it delivers at
        // normal incidence, for each of the three light types (README, "Background";
        // KHR_lights_punctual). Invariants: finite even for a light at the surface (no closer
        // than kMinLightDistance); nothing beyond a light's range (range_window, when
        // light.range > 0); nothing outside a spot light's outer cone.
        // TODO 3: the radiance this light reflects towards the eye: the README's diffuse and
        // specular BRDFs (u.specular, u.shininess) under the cosine law; nothing from behind
        // the surface, decided per lane. The eye is at the view-space origin, or along +Z from
        // everywhere when u.orthographic. pow() is given.
        (void)light, (void)range_window<Float>, (void)kMinLightDistance;
    }
    // TODO 4: add the emission.
    // TODO 5: under AoApply::All, the lecture's last step: the final AO multiplies the final
    // lighting result, all of it. AoApply::Ambient leaves the sum as it is.
    // Given: no Inf reaches the tone map; negatives become 0 and a NaN stays visible.
    (void)trace;
    const auto cap = [](Float c) { return select(c < 0.0f, Float{} + 0.0f, min(c, Float{} + kMaxRadiance)); };
    return {cap(colour.x), cap(colour.y), cap(colour.z)};
}
TESSERA_SCALAR_ONLY(template vec3<float> lighting_fragment<float>(const SurfaceInputs<float>&, const LightingUniforms&, LightingTrace*);)

}  // namespace tessera::shaders

// Given: how the engine feeds your shader the G-buffer and runs it.
#include "shaders_cpp/lighting_entry.inl"
