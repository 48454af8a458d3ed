// Stage 3: the AO blur, one source for one pixel (Float = float) and for W pixels at a time.
#include "shaders_cpp/blur.hpp"

#include <algorithm>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/lib/texture.hpp"

namespace tessera::shaders {
namespace {

// The pixel a tap read, for the trace (the borders clamp).
template <class Float>
BlurTap tap_of(const Invocation<Float>& inv, const ImageR32F& ao, int dx, int dy, float value, float weight) {
    return {std::clamp(inv.i0 * inv.step + dx, 0, ao.width() - 1), std::clamp(inv.j * inv.step + dy, 0, ao.height() - 1), value, weight};
}

}  // namespace

template <class Float>
Float blur_box4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, BlurTrace* trace) {
    Float sum = Float{} + 0.0f;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) {
            const Float tap = texel_clamped(ao, inv, dx, dy);
            sum += tap;
            if constexpr (kScalar<Float>)
                if (trace) trace->taps.push_back(tap_of(inv, ao, dx, dy, tap, 1.0f));
        }
    return sum / 16.0f;
}
TESSERA_SCALAR_ONLY(template float blur_box4_fragment<float>(const Invocation<float>&, const ImageR32F&, BlurTrace*);)

template <class Float>
Float blur_bilateral4_fragment(const Invocation<Float>& inv, const ImageR32F& ao, const ImageRGBA32F& position, float sigma,
                               BlurTrace* trace) {
    const vec4<Float> centre = texel(position, inv);
    Float sum = Float{} + 0.0f, weights = Float{} + 0.0f;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) {
            const vec4<Float> p = texel_clamped(position, inv, dx, dy);
            const Float d = (p.z - centre.z) / sigma;
            // Background taps weigh 0.
            const Float w = select(p.w != 0.0f, exp(-0.5f * d * d), Float{} + 0.0f);
            const Float tap = texel_clamped(ao, inv, dx, dy);
            sum += w * tap;
            weights += w;
            if constexpr (kScalar<Float>)
                if (trace) trace->taps.push_back(tap_of(inv, ao, dx, dy, tap, w));
        }
    // The tap at the pixel itself is in the window (offsets -2..1 include 0), so a covered
    // pixel has weights >= 1. A background pixel keeps its own value: nothing to blur.
    return select(centre.w != 0.0f, sum / weights, texel(ao, inv));
}
TESSERA_SCALAR_ONLY(template float blur_bilateral4_fragment<float>(const Invocation<float>&, const ImageR32F&, const ImageRGBA32F&, float,
                                                                   BlurTrace*);)

}  // namespace tessera::shaders

#include "shaders_cpp/blur_entry.inl"
