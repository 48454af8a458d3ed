// The texture unit (shaders_cpp/texture.hpp): from a pixel's UV and its derivatives to a
// filtered colour. One function per step, in the order the hardware runs them.
#include "shaders_cpp/texture.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/texture_fetch.hpp"

namespace tessera::shaders {

glm::vec4 sample_level(const Texture& tex, const Sampler& s, int level, glm::vec2 uv, Filter filter) {
    const TexelLevel l = level_of(tex, level);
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
