// Lab 8: texture filtering and mip-mapping. Edit this file only; see README.md in this folder.
//
// The texture unit: from a pixel's UV and its derivatives (how far the UV moves one pixel right,
// uv_dx, and one row down, uv_dy) to a filtered colour. The types are in
// shaders_cpp/texture.hpp; the mip chain is built for you (engine/scene/mip_chain.cpp).
#include "shaders_cpp/texture.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"

namespace tessera::shaders {
namespace {

// Given: one level of the chain as the sampler reads it.
struct Level {
    int width, height;
    const glm::vec4* texels;
};

Level level_of(const Texture& t, int level) {
    if (level == 0) return {t.width, t.height, t.texels.data()};
    const TextureLevel& l = t.mips[static_cast<std::size_t>(level - 1)];
    return {l.width, l.height, l.texels.data()};
}

// Given: texel index for integer coordinate i under a wrap mode (OpenGL 4.6 spec, 8.14.2).
int wrap(int i, int size, Wrap mode) {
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

// Given: the texel at integer coordinates (x, y) of a level, wrapped.
glm::vec4 fetch(const Level& l, const Sampler& s, int x, int y) {
    x = wrap(x, l.width, s.wrap_s);
    y = wrap(y, l.height, s.wrap_t);
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(x)];
}

// Given: floor() of a texel coordinate as an int, safe for huge or NaN uv (they map to texel 0).
int floor_to_int(float v) {
    if (!(std::fabs(v) < 1.0e9f)) return 0;
    return static_cast<int>(std::floor(v));
}

// Given: f.probes lookups spaced f.probe_step apart along the footprint, centred on uv, averaged.
template <class Probe>
glm::vec4 average_probes(const Footprint& f, glm::vec2 uv, Probe&& probe) {
    if (f.probes == 1) return probe(uv);
    glm::vec4 sum(0.0f);
    for (int i = 0; i < f.probes; ++i) sum += probe(uv + (static_cast<float>(i) + 0.5f - 0.5f * static_cast<float>(f.probes)) * f.probe_step);
    return sum / static_cast<float>(f.probes);
}

}  // namespace

glm::vec4 sample_level(const Texture& tex, const Sampler& s, int level, glm::vec2 uv, Filter filter) {
    const Level l = level_of(tex, level);
    // glTF: uv (0, 0) is the first texel of the first row of the image, and a level of W x H
    // texels spans uv [0, 1] with texel i covering [i / W, (i + 1) / W).
    const float u = uv.x * static_cast<float>(l.width), v = uv.y * static_cast<float>(l.height);
    // Nearest (given): the texel the point lies in.
    // TODO 1: Filter::Linear, bilinear filtering: the four texels whose *centres* surround the
    // point, weighted by how close the point is to each (README, "Bilinear"). fetch() wraps
    // the coordinates, so the neighbours of an edge texel follow the sampler's wrap mode.
    (void)filter;
    return fetch(l, s, floor_to_int(u), floor_to_int(v));
}

Footprint footprint(const Texture& tex, const Sampler& s, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    Footprint f;
    // TODO 2: the level of detail, lambda (README, "Which level"): log2 of how many texels the
    // pixel's footprint spans along its longer axis. Measure the axes in texels of level 0,
    // not in UV units. Use the log2 of shaders_cpp/lib/math.hpp (log2(x) for a float x), so
    // that the level is the same on every platform. Set base_lod and lod (the same, here).
    // TODO 3: anisotropic filtering, where s.max_anisotropy > 1 and the footprint spans more than
    // one texel (README, "Anisotropic"): how many probes share the long axis, the UV step from
    // one probe to the next along that axis, and the level each probe reads.
    (void)tex, (void)s, (void)duv_dx, (void)duv_dy;
    return f;
}

glm::vec4 texture_grad(const TextureBinding& t, glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    const Texture& tex = *t.texture;
    const Sampler& s = t.sampler;
    const Footprint f = footprint(tex, s, duv_dx, duv_dy);
    // TODO 4: magnification or minification (README, "Magnification"): a magnified texture is
    // level 0 read through s.mag_filter. Mind the switch-over point c, and a lambda that is NaN.
    // TODO 5: minification without mipmaps (s.mipmap == MipmapMode::None): level 0 through
    // s.min_filter, each of the footprint's probes averaged (average_probes).
    // TODO 6: MipmapMode::Nearest: the level nearest lambda (OpenGL 4.6, equation 8.10), never
    // past the chain's last level (the chain has tex.levels() levels, level 0 included).
    // TODO 7: MipmapMode::Linear, trilinear: the two levels around lambda, blended by lambda's
    // fraction (equation 8.11).
    (void)f, (void)duv_dx, (void)duv_dy;
    return sample_level(tex, s, 0, uv, s.mag_filter);
}

glm::vec4 texture(const Texture& tex, glm::vec2 uv) { return sample_level(tex, tex.sampler, 0, uv, tex.sampler.mag_filter); }

}  // namespace tessera::shaders
