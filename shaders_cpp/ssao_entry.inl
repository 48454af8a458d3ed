// How the engine runs the SSAO shader: the part given to lab 3 and the solution alike (each
// includes it at its end). The background mask, the block loop and the instantiations for this
// object's lane types.
namespace tessera::shaders {

template <class Float>
MaskOf<Float> ssao_runs(const Invocation<Float>& inv, const SsaoInputs& in) {
    return texel(in.position, inv).w != 0.0f;
}
TESSERA_SCALAR_ONLY(template bool ssao_runs<float>(const Invocation<float>&, const SsaoInputs&);)

template <class Float>
Float ssao_shade(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace) {
    const MaskOf<Float> covered = ssao_runs(inv, in);
    if (!any(covered)) return Float{} + 1.0f;
    return select(covered, ssao_fragment(inv, in, u, trace), Float{} + 1.0f);
}
TESSERA_SCALAR_ONLY(template float ssao_shade<float>(const Invocation<float>&, const SsaoInputs&, const SsaoUniforms&, SsaoTrace*);)

template <class Float>
void ssao_block(const Block& block, const SsaoInputs& in, const SsaoUniforms& u, ImageR32F& out, SsaoTrace* trace) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, ssao_shade(inv, in, u, trace)); });
}
TESSERA_SHADER_ENTRY(ssao_block, const Block&, const SsaoInputs&, const SsaoUniforms&, ImageR32F&, SsaoTrace*)

}  // namespace tessera::shaders
