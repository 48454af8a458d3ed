// The part of the BRDF given to lab 9 and the solution alike (each includes it at its end): the
// instantiations of its functions for this object's lane types (float and 4 lanes in the base
// object, 8 or 16 in the AVX2 and AVX-512 ones), which the lighting shader and the path tracer
// call; and how a grader or a tool runs it on lanes, W inputs at a time from plain arrays
// (structure of arrays), the outputs stored the same way.
namespace tessera::shaders {

#define TESSERA_BRDF_ONE(T, unused)                                                                                   \
    template T distribution_ggx<T>(T, T);                                                                            \
    template T visibility_smith_ggx<T>(T, T, T);                                                                     \
    template vec3<T> fresnel_schlick<T>(const vec3<T>&, T);                                                          \
    template vec3<T> specular_f0<T>(const BrdfMaterial<T>&);                                                         \
    template vec3<T> diffuse_colour<T>(const BrdfMaterial<T>&);                                                      \
    template BrdfTerms<T> brdf_metallic_roughness<T>(const BrdfMaterial<T>&, const vec3<T>&, const vec3<T>&, const vec3<T>&);
TESSERA_LANES_OF(TESSERA_ISA)(TESSERA_BRDF_ONE, 0)
#undef TESSERA_BRDF_ONE

template <class Float>
void brdf_batch(const BrdfBatch& b) {
    constexpr int W = kWidth<Float>;
    for (int i = 0; i < b.count; i += W) {
        const int n = b.count - i < W ? b.count - i : W;
        auto at = [&](const float* p) {
            if constexpr (kScalar<Float>) return p[i];
            else return simd::load_first<Float>(p + i, n);
        };
        auto put = [&](float* p, Float v) {
            if constexpr (kScalar<Float>) p[i] = v;
            else simd::store_first(p + i, v, n);
        };
        const vec3<Float> nrm{at(b.n[0]), at(b.n[1]), at(b.n[2])}, l{at(b.l[0]), at(b.l[1]), at(b.l[2])}, v{at(b.v[0]), at(b.v[1]), at(b.v[2])};
        const BrdfMaterial<Float> m{{at(b.base_color[0]), at(b.base_color[1]), at(b.base_color[2])}, at(b.metallic), at(b.roughness)};
        const BrdfTerms<Float> f = brdf_metallic_roughness(m, nrm, l, v);
        put(b.diffuse[0], f.diffuse.x), put(b.diffuse[1], f.diffuse.y), put(b.diffuse[2], f.diffuse.z);
        put(b.specular[0], f.specular.x), put(b.specular[1], f.specular.y), put(b.specular[2], f.specular.z);
    }
}
TESSERA_SHADER_ENTRY(brdf_batch, const BrdfBatch&)

}  // namespace tessera::shaders
