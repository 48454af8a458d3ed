// How the engine runs the blur: the part given to lab 4 and the solution alike (each includes
// it at its end). The block loop and the instantiations for this object's lane types.
namespace tessera::shaders {

template <class Float>
void blur_block(const Block& block, const BlurInputs& in, const BlurUniforms& u, ImageR32F& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) {
        store(out, inv, u.bilateral ? blur_bilateral4_fragment(inv, in.ao, *in.position, u.sigma, nullptr) : blur_box4_fragment(inv, in.ao, nullptr));
    });
}
TESSERA_SHADER_ENTRY(blur_block, const Block&, const BlurInputs&, const BlurUniforms&, ImageR32F&)

}  // namespace tessera::shaders
