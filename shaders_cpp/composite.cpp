// Stage 5: the composite, one source for one pixel (Float = float) and W pixels at a time.
#include "shaders_cpp/composite.hpp"

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {

template <class Float>
vec3<Float> tone_map_aces(vec3<Float> x) {
    // NaN and negative values map to 0, and anything past the curve's shoulder to its limit,
    // so a stray Inf in the HDR input cannot become NaN here (Inf / Inf).
    const auto bounded = [](Float c) { return select(c > 0.0f, min(c, Float{} + 65504.0f), Float{} + 0.0f); };
    x = {bounded(x.x), bounded(x.y), bounded(x.z)};
    const auto aces = [](Float c) {
        const Float mapped = (c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f);
        return clamp(mapped, Float{} + 0.0f, Float{} + 1.0f);
    };
    return {aces(x.x), aces(x.y), aces(x.z)};
}
TESSERA_SCALAR_ONLY(template vec3<float> tone_map_aces<float>(vec3<float>);)

template <class Float>
vec4<IntOf<Float>> composite_fragment(const vec3<Float>& hdr, const CompositeUniforms& u) {
    const vec3<Float> mapped = tone_map_aces(hdr * u.exposure);
    // The display expects sRGB: encode each channel (IEC 61966-2-1), then quantise to 8 bits.
    return {unorm8(linear_to_srgb(mapped.x)), unorm8(linear_to_srgb(mapped.y)), unorm8(linear_to_srgb(mapped.z)), IntOf<Float>{} + 255};
}
TESSERA_SCALAR_ONLY(template vec4<std::int32_t> composite_fragment<float>(const vec3<float>&, const CompositeUniforms&);)

template <class Float>
void composite_block(const Block& block, const ImageRGB32F& hdr, const CompositeUniforms& u, ImageRGBA8& out) {
    for_each_invocation<Float>(block, [&](const Invocation<Float>& inv) { store(out, inv, composite_fragment(texel(hdr, inv), u)); });
}
TESSERA_SHADER_ENTRY(composite_block, const Block&, const ImageRGB32F&, const CompositeUniforms&, ImageRGBA8&)

}  // namespace tessera::shaders
