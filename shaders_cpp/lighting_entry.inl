// How the engine runs the lighting shader: the part given to lab 5 and the solution alike
// (each includes it at its end). The G-buffer's values at an invocation's pixels, the block
// loop with the background left black, and the instantiations for this object's lane types.
namespace tessera::shaders {

template <class Float>
SurfaceInputs<Float> lighting_inputs(const LightingImages& g, const Invocation<Float>& inv, MaskOf<Float>& covered) {
    const vec4<Float> p = texel(g.position, inv);
    covered = p.w != 0.0f;
    // SSAO and the material's baked AO estimate the same thing, how much of the ambient light
    // reaches the point, from different evidence (the depth buffer; the artist's bake, which
    // also sees what the screen does not). Their minimum darkens a crease that both see once,
    // where their product would darken it twice.
    Float ao = g.ambient_occlusion ? texel(*g.ambient_occlusion, inv) : Float{} + 1.0f;
    if (g.occlusion) ao = min(ao, texel(*g.occlusion, inv));
    SurfaceInputs<Float> in{p.xyz(), texel(g.normal, inv), texel_srgb8(g.albedo, inv),
                            g.emissive ? texel(*g.emissive, inv) : vec3<Float>(glm::vec3(0.0f)), ao};
    if (g.material) {
        const vec2<Float> mr = texel(*g.material, inv);
        in.metallic = mr.x, in.roughness = mr.y;
    }
    return in;
}
TESSERA_SCALAR_ONLY(template SurfaceInputs<float> lighting_inputs<float>(const LightingImages&, const Invocation<float>&, bool&);)

template <class Float>
void lighting_block(const Block& block, const LightingImages& g, const LightingUniforms& u, ImageRGB32F& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) {
        MaskOf<Float> covered;
        const SurfaceInputs<Float> in = lighting_inputs(g, inv, covered);
        const vec3<Float> black(glm::vec3(0.0f));
        store(out, inv, any(covered) ? select(covered, lighting_fragment(in, u, nullptr), black) : black);
    });
}
TESSERA_SHADER_ENTRY(lighting_block, const Block&, const LightingImages&, const LightingUniforms&, ImageRGB32F&)

}  // namespace tessera::shaders
