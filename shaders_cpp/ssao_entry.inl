// How the engine runs the SSAO shader: the part given to lab 3 and the solution alike (each
// includes it at its end). The block loop and the instantiations for this object's lane types.
namespace tessera::shaders {

template <class Float>
void ssao_block(const Block& block, const SsaoInputs& in, const SsaoUniforms& u, ImageR32F& out, SsaoTrace* trace) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, ssao_fragment(inv, in, u, trace)); });
}
TESSERA_SHADER_ENTRY(ssao_block, const Block&, const SsaoInputs&, const SsaoUniforms&, ImageR32F&, SsaoTrace*)

}  // namespace tessera::shaders
