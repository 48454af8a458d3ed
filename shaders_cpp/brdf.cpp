// glTF 2.0 Appendix B, "BRDF Implementation": one source for one pixel (Float = float) and for
// W pixels at once. Every function is a formula of the appendix, in its order.
#include "shaders_cpp/brdf.hpp"

#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/math.hpp"

namespace tessera::shaders {
template <class Float>
Float distribution_ggx(Float n_dot_h, Float alpha) {
    const Float a2 = alpha * alpha;
    const Float d = n_dot_h * n_dot_h * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

template <class Float>
Float visibility_smith_ggx(Float n_dot_l, Float n_dot_v, Float alpha) {
    const Float a2 = alpha * alpha;
    const Float ggx_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0f - a2) + a2);
    const Float ggx_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0f - a2) + a2);
    return 0.5f / (ggx_v + ggx_l);
}

template <class Float>
vec3<Float> fresnel_schlick(const vec3<Float>& f0, Float v_dot_h) {
    const Float k = 1.0f - clamp(v_dot_h, Float{} + 0.0f, Float{} + 1.0f);
    const Float k5 = (k * k) * (k * k) * k;
    return f0 + (vec3<Float>(glm::vec3(1.0f)) - f0) * k5;
}

// The appendix's mix: a dielectric's F0 is 4 % white and its diffuse colour its base colour; a
// metal's F0 is its base colour and it diffuses nothing.
template <class Float>
vec3<Float> specular_f0(const BrdfMaterial<Float>& m) {
    return vec3<Float>(glm::vec3(0.04f)) * (1.0f - m.metallic) + m.base_color * m.metallic;
}

template <class Float>
vec3<Float> diffuse_colour(const BrdfMaterial<Float>& m) {
    return m.base_color * (1.0f - m.metallic);
}

template <class Float>
BrdfTerms<Float> brdf_metallic_roughness(const BrdfMaterial<Float>& m, const vec3<Float>& n, const vec3<Float>& l,
                                         const vec3<Float>& v) {
    const Float alpha = max(m.roughness * m.roughness, Float{} + kMinBrdfAlpha);
    const vec3<Float> h = normalize(l + v);
    const Float n_dot_l = max(dot(n, l), Float{} + kMinBrdfCosine);
    const Float n_dot_v = max(dot(n, v), Float{} + kMinBrdfCosine);
    const Float n_dot_h = clamp(dot(n, h), Float{} + 0.0f, Float{} + 1.0f);
    const vec3<Float> f = fresnel_schlick(specular_f0(m), dot(v, h));
    // What the specular lobe reflects is not diffused: (1 - F) scales the Lambertian lobe.
    const vec3<Float> diffuse = (vec3<Float>(glm::vec3(1.0f)) - f) * diffuse_colour(m) / kPi;
    const vec3<Float> specular = f * (distribution_ggx(n_dot_h, alpha) * visibility_smith_ggx(n_dot_l, n_dot_v, alpha));
    return {diffuse, specular};
}

}  // namespace tessera::shaders

#include "shaders_cpp/brdf_entry.inl"
