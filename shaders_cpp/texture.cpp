// The texture unit (shaders_cpp/texture.hpp): from a pixel's UV and its derivatives to a
// filtered colour. One function per step, in the order the hardware runs them.
#include "shaders_cpp/texture.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"

namespace tessera::shaders {
namespace {

// One level of the chain as the sampler reads it.
struct Level {
    int width, height;
    const glm::vec4* texels;
};

Level level_of(const Texture& t, int level) {
    if (level == 0) return {t.width, t.height, t.texels.data()};
    const TextureLevel& l = t.mips[static_cast<std::size_t>(level - 1)];
    return {l.width, l.height, l.texels.data()};
}

// Texel index for integer coordinate i under a wrap mode (OpenGL 4.6 spec, 8.14.2).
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

glm::vec4 fetch(const Level& l, const Sampler& s, int x, int y) {
    x = wrap(x, l.width, s.wrap_s);
    y = wrap(y, l.height, s.wrap_t);
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(x)];
}

// floor() of a texel coordinate as an int, safe for huge or NaN uv (they map to texel 0).
int floor_to_int(float v) {
    if (!(std::fabs(v) < 1.0e9f)) return 0;
    return static_cast<int>(std::floor(v));
}

// Several probes along the footprint's long axis, centred on uv, averaged: each covers 1/N of
// the footprint, at a level N times finer than one probe would need.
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
    // glTF: uv (0, 0) is the first texel of the first row of the image.
    const float u = uv.x * static_cast<float>(l.width), v = uv.y * static_cast<float>(l.height);
    if (filter == Filter::Nearest) return fetch(l, s, floor_to_int(u), floor_to_int(v));
    // Bilinear: the four texels whose centres surround (u, v), weighted by distance.
    const float fu = u - 0.5f, fv = v - 0.5f;
    const int x0 = floor_to_int(fu), y0 = floor_to_int(fv);
    const float tx = std::isfinite(fu) ? fu - std::floor(fu) : 0.0f, ty = std::isfinite(fv) ? fv - std::floor(fv) : 0.0f;
    const glm::vec4 top = (1.0f - tx) * fetch(l, s, x0, y0) + tx * fetch(l, s, x0 + 1, y0);
    const glm::vec4 bottom = (1.0f - tx) * fetch(l, s, x0, y0 + 1) + tx * fetch(l, s, x0 + 1, y0 + 1);
    return (1.0f - ty) * top + ty * bottom;
}

Footprint footprint(const Texture& tex, const Sampler& s, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    // The footprint's two axes in texels (OpenGL 4.6, equation 8.7: rho = max of their lengths).
    const glm::vec2 size(static_cast<float>(tex.width), static_cast<float>(tex.height));
    const float px = glm::length(duv_dx * size), py = glm::length(duv_dy * size);
    const float longer = std::max(px, py), shorter = std::min(px, py);
    Footprint f;
    // Anisotropic: N = min(ceil(P_max / P_min), maxAnisotropy) probes share the long axis, so
    // each needs a level for P_max / N texels (EXT_texture_filter_anisotropic).
    if (s.max_anisotropy > 1 && longer > 1.0f) {
        const float ratio = shorter > 0.0f ? std::ceil(longer / shorter) : static_cast<float>(s.max_anisotropy);
        f.probes = ratio < static_cast<float>(s.max_anisotropy) ? std::max(1, static_cast<int>(ratio)) : s.max_anisotropy;
        f.probe_step = (px >= py ? duv_dx : duv_dy) / static_cast<float>(f.probes);
    }
    // lambda = log2(rho): 0 where a pixel spans one texel, 1 where it spans two. The shader
    // library's log2 (not libm's), so the level is the same on every platform.
    f.base_lod = log2(longer);
    f.lod = f.probes == 1 ? f.base_lod : log2(longer / static_cast<float>(f.probes));
    return f;
}

glm::vec4 texture_grad(const TextureBinding& t, glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    const Texture& tex = *t.texture;
    const Sampler& s = t.sampler;
    const Footprint f = footprint(tex, s, duv_dx, duv_dy);
    // Magnification (lambda <= c, NaN included): level 0 through the magnification filter. c is
    // 0.5 where a LINEAR magnification meets a NEAREST_MIPMAP_* minification, so that the
    // switch-over shows no seam (OpenGL 4.6, 8.15). The test is on the whole footprint: one
    // that spans several texels along its long axis is minified even where its probes each
    // read level 0.
    const float c = s.mag_filter == Filter::Linear && s.min_filter == Filter::Nearest && s.mipmap != MipmapMode::None ? 0.5f : 0.0f;
    if (!(f.base_lod > c)) return sample_level(tex, s, 0, uv, s.mag_filter);
    const int last = tex.levels() - 1;
    const float lod = std::clamp(f.lod, 0.0f, static_cast<float>(last));  // finite from here on (NaN failed the test above)
    switch (s.mipmap) {
        case MipmapMode::None:
            return average_probes(f, uv, [&](glm::vec2 p) { return sample_level(tex, s, 0, p, s.min_filter); });
        case MipmapMode::Nearest: {
            // The level nearest lambda: d = ceil(lambda + 1/2) - 1 (OpenGL 4.6, equation 8.10).
            const int d = lod <= 0.5f ? 0 : std::min(last, static_cast<int>(std::ceil(lod + 0.5f)) - 1);
            return average_probes(f, uv, [&](glm::vec2 p) { return sample_level(tex, s, d, p, s.min_filter); });
        }
        default: {
            // Trilinear: the two levels around lambda, blended by its fraction (equation 8.11).
            const int d1 = static_cast<int>(std::floor(lod));
            const int d2 = std::min(last, d1 + 1);
            const float blend = lod - static_cast<float>(d1);
            return average_probes(f, uv, [&](glm::vec2 p) {
                const glm::vec4 fine = sample_level(tex, s, d1, p, s.min_filter);
                return d2 == d1 ? fine : (1.0f - blend) * fine + blend * sample_level(tex, s, d2, p, s.min_filter);
            });
        }
    }
}

glm::vec4 texture(const Texture& tex, glm::vec2 uv) { return sample_level(tex, tex.sampler, 0, uv, tex.sampler.mag_filter); }

}  // namespace tessera::shaders
