#pragma once
// glTF 2.0's metallic-roughness BRDF (the spec's Appendix B): a Lambertian diffuse lobe and a
// microfacet specular lobe with the Trowbridge-Reitz (GGX) distribution, the height-correlated
// Smith visibility term and Schlick's Fresnel, mixed by `metallic`: a dielectric reflects F0 =
// 0.04 white and diffuses its base colour; a metal reflects its base colour and diffuses
// nothing. Lab 9 writes brdf.cpp; the lighting pass (shaders_cpp/lighting.cpp) and the path
// tracer (reference/path_tracer.cpp) both call it, so the reference and the raster share one BRDF.
#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/vec.hpp"

namespace tessera::shaders {

// A surface point's material, as the G-buffer stores it.
template <class Float>
struct BrdfMaterial {
    vec3<Float> base_color;  // linear
    Float metallic;          // 0 dielectric .. 1 metal
    Float roughness;         // perceptual roughness; alpha = roughness^2
};

// The two lobes of f(l, v), per steradian (multiply by the irradiance and n.l for radiance).
template <class Float>
struct BrdfTerms {
    vec3<Float> diffuse;
    vec3<Float> specular;
};

// The smallest alpha: a point light on a perfect mirror is a delta, and D's peak, 1 / (pi
// alpha^2), must stay finite (Filament clamps the perceptual roughness to 0.045 for the same
// reason). Every user of alpha = roughness^2 clamps it here.
constexpr float kMinBrdfAlpha = 0.045f * 0.045f;
// Below this, n.v and n.l are taken as this: a normal-mapped or interpolated normal can face a
// little away from a point the eye or the light still sees, and V divides by both.
constexpr float kMinBrdfCosine = 1e-4f;

// The GGX normal distribution D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2).
template <class Float>
Float distribution_ggx(Float n_dot_h, Float alpha);

// The height-correlated Smith visibility V = G / (4 |n.l| |n.v|) (Heitz 2014, eq. 99).
template <class Float>
Float visibility_smith_ggx(Float n_dot_l, Float n_dot_v, Float alpha);

// Schlick's Fresnel: F0 + (1 - F0) (1 - v.h)^5.
template <class Float>
vec3<Float> fresnel_schlick(const vec3<Float>& f0, Float v_dot_h);

// The material's reflectance at normal incidence, F0, and its diffuse colour, by metallic.
template <class Float>
vec3<Float> specular_f0(const BrdfMaterial<Float>& m);
template <class Float>
vec3<Float> diffuse_colour(const BrdfMaterial<Float>& m);

// f(l, v) at a point with unit normal n, unit light direction l and unit view direction v, all
// pointing away from the surface. Where n.l <= 0 the caller adds nothing.
template <class Float>
BrdfTerms<Float> brdf_metallic_roughness(const BrdfMaterial<Float>& m, const vec3<Float>& n, const vec3<Float>& l,
                                         const vec3<Float>& v);

// Many evaluations at once, in structure-of-arrays form: count inputs (each array count floats)
// and outputs. brdf_batch<Float> runs them one (Float = float) or W at a time (brdf_entry.inl).
struct BrdfBatch {
    int count = 0;
    const float* base_color[3] = {};
    const float* metallic = nullptr;
    const float* roughness = nullptr;
    const float* n[3] = {};
    const float* l[3] = {};
    const float* v[3] = {};
    float* diffuse[3] = {};
    float* specular[3] = {};
};
template <class Float>
void brdf_batch(const BrdfBatch& batch);

// The fraction of a sky's radiance each lobe reflects toward v (its directional albedo): what
// the ambient term multiplies. The diffuse colour, and the specular lobe's albedo by Karis's
// analytic fit of the split-sum integral ("Physically Based Shading on Mobile", 2014, after
// Lazarov 2013): F0 scaled and biased by functions of roughness and n.v.
template <class Float>
BrdfTerms<Float> ambient_reflectance(const BrdfMaterial<Float>& m, Float n_dot_v) {
    const Float nv = clamp(n_dot_v, Float{} + kMinBrdfCosine, Float{} + 1.0f);
    const Float r_x = m.roughness * -1.0f + 1.0f, r_y = m.roughness * -0.0275f + 0.0425f;
    const Float r_z = m.roughness * -0.572f + 1.04f, r_w = m.roughness * 0.022f - 0.04f;
    const Float a004 = min(r_x * r_x, exp2(nv * -9.28f)) * r_x + r_y;
    const Float scale = a004 * -1.04f + r_z, bias = a004 * 1.04f + r_w;
    return {diffuse_colour(m), specular_f0(m) * scale + vec3<Float>(glm::vec3(1.0f)) * bias};
}

}  // namespace tessera::shaders
