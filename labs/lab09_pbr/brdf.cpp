// Lab 9: glTF's metallic-roughness BRDF. Edit this file only; see README.md in this folder.
//
// `Float` is float for one pixel (what you step through) and a vector of W pixels' values when
// tessera render runs fast: the same code for both. Use the shader library's operations (dot,
// sqrt, max, clamp, select; shaders_cpp/lib/vec.hpp and math.hpp), not std::, so that both
// instantiations compile.
#include "shaders_cpp/brdf.hpp"

#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/math.hpp"

namespace tessera::shaders {
// TODO 1: the Trowbridge-Reitz (GGX) distribution D of the half vector (README, "D").
template <class Float>
Float distribution_ggx(Float n_dot_h, Float alpha) {
    (void)n_dot_h, (void)alpha;
    return Float{} + 1.0f / kPi;  // placeholder: every microfacet orientation alike
}

// TODO 2: the height-correlated Smith visibility V, G divided by 4 |n.l| |n.v| (README, "V").
template <class Float>
Float visibility_smith_ggx(Float n_dot_l, Float n_dot_v, Float alpha) {
    (void)n_dot_l, (void)n_dot_v, (void)alpha;
    return Float{} + 0.25f;  // placeholder: no shadowing or masking
}

// TODO 3: Schlick's approximation of the Fresnel reflectance at the angle v.h (README, "F").
template <class Float>
vec3<Float> fresnel_schlick(const vec3<Float>& f0, Float v_dot_h) {
    (void)v_dot_h;
    return f0;  // placeholder: the same at every angle
}

// TODO 4: F0 and the diffuse colour, mixed by metallic (README, "The mix").
template <class Float>
vec3<Float> specular_f0(const BrdfMaterial<Float>& m) {
    (void)m;
    return vec3<Float>(glm::vec3(0.04f));  // placeholder: every surface a dielectric
}

template <class Float>
vec3<Float> diffuse_colour(const BrdfMaterial<Float>& m) {
    return m.base_color;  // placeholder: every surface diffuses its base colour
}

// TODO 5: the whole BRDF (README, "f"): alpha from the roughness (clamped by kMinBrdfAlpha), the
// half vector, the cosines (clamped by kMinBrdfCosine), then the two lobes.
template <class Float>
BrdfTerms<Float> brdf_metallic_roughness(const BrdfMaterial<Float>& m, const vec3<Float>& n, const vec3<Float>& l,
                                         const vec3<Float>& v) {
    (void)n, (void)l, (void)v;
    return {diffuse_colour(m) / kPi, vec3<Float>(glm::vec3(0.0f))};  // placeholder: Lambert alone
}

}  // namespace tessera::shaders

#include "shaders_cpp/brdf_entry.inl"
