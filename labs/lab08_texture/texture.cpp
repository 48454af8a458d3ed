// Lab 8: texture filtering and mip-mapping. Edit this file only; see README.md in this folder.
//
// The texture unit: from a pixel's UV and its derivatives (how far the UV moves one pixel right,
// uv_dx, and one row down, uv_dy) to a filtered colour. The types are in
// shaders_cpp/texture.hpp; the mip chain is built for you (engine/scene/mip_chain.cpp), and
// the given machinery (level_of, fetch with the wrap modes, floor_to_int, average_probes) is
// in shaders_cpp/texture_fetch.hpp.
#include "shaders_cpp/texture.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "shaders_cpp/lib/math.hpp"
#include "shaders_cpp/texture_fetch.hpp"

namespace tessera::shaders {

glm::vec4 sample_level(const Texture& tex, const Sampler& s, int level, glm::vec2 uv, Filter filter) {
    const TexelLevel l = level_of(tex, level);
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
