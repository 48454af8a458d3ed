#pragma once
// The texture unit's fixed machinery, under the filters of shaders_cpp/texture.cpp (lab 8's
// file, which a student writes; these are given to the starter and the solution alike): a
// mip level as the sampler reads it, the wrap modes, one texel fetch, and the averaging of
// anisotropic probes. Only the base object compiles texture.cpp, so these are plain inline
// functions.
#include <cmath>
#include <cstddef>

#include "shaders_cpp/texture.hpp"

namespace tessera::shaders {

// One level of the chain as the sampler reads it.
struct TexelLevel {
    int width, height;
    const glm::vec4* texels;
};

inline TexelLevel level_of(const Texture& t, int level) {
    if (level == 0) return {t.width, t.height, t.texels.data()};
    const TextureLevel& l = t.mips[static_cast<std::size_t>(level - 1)];
    return {l.width, l.height, l.texels.data()};
}

// Texel index for integer coordinate i under a wrap mode (OpenGL 4.6 spec, 8.14.2).
inline int wrap(int i, int size, Wrap mode) {
    switch (mode) {
        case Wrap::ClampToEdge: return i < 0 ? 0 : (i >= size ? size - 1 : i);
        case Wrap::MirroredRepeat: {
            const int period = 2 * size;
            int m = i % period;
            if (m < 0) m += period;
            return m < size ? m : period - 1 - m;
        }
        default: {
            int m = i % size;
            return m < 0 ? m + size : m;
        }
    }
}

// The texel at integer coordinates (x, y) of a level, wrapped by the sampler's modes.
inline glm::vec4 fetch(const TexelLevel& l, const Sampler& s, int x, int y) {
    x = wrap(x, l.width, s.wrap_s);
    y = wrap(y, l.height, s.wrap_t);
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(x)];
}

// floor() of a texel coordinate as an int, safe for huge or NaN uv (they map to texel 0).
inline int floor_to_int(float v) {
    if (!(std::fabs(v) < 1.0e9f)) return 0;
    return static_cast<int>(std::floor(v));
}

// f.probes lookups spaced f.probe_step apart along the footprint's long axis, centred on uv,
// averaged: each covers 1/N of the footprint, at a level N times finer than one probe needs.
template <class Probe>
glm::vec4 average_probes(const Footprint& f, glm::vec2 uv, Probe&& probe) {
    if (f.probes == 1) return probe(uv);
    glm::vec4 sum(0.0f);
    for (int i = 0; i < f.probes; ++i) sum += probe(uv + (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(f.probes)) * f.probe_step);
    return sum / static_cast<float>(f.probes);
}

}  // namespace tessera::shaders
