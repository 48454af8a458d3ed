#include "scene/mip_chain.hpp"

#include <algorithm>

namespace tessera {
namespace {

// The weights of a box reduction of `from` samples to `to` (to <= from): destination i covers
// [i * from / to, (i + 1) * from / to) of the source, in source texels, each source texel
// weighted by how much of it lies inside. Rows of (first source index, weights).
struct Tap {
    int first = 0;
    std::vector<float> weights;
};

std::vector<Tap> box_taps(int from, int to) {
    std::vector<Tap> taps(static_cast<std::size_t>(to));
    const double scale = static_cast<double>(from) / static_cast<double>(to);
    for (int i = 0; i < to; ++i) {
        const double lo = i * scale, hi = (i + 1) * scale;
        Tap& t = taps[static_cast<std::size_t>(i)];
        t.first = static_cast<int>(lo);
        for (int s = t.first; s < from && s < hi; ++s) {
            const double overlap = std::min(hi, s + 1.0) - std::max(lo, static_cast<double>(s));
            if (overlap > 0.0) t.weights.push_back(static_cast<float>(overlap / scale));
        }
    }
    return taps;
}

TextureLevel reduce(const glm::vec4* src, int w, int h) {
    TextureLevel out;
    out.width = std::max(1, w / 2);
    out.height = std::max(1, h / 2);
    const std::vector<Tap> tx = box_taps(w, out.width), ty = box_taps(h, out.height);
    // Rows first (w x h -> w' x h), then columns (-> w' x h').
    std::vector<glm::vec4> rows(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < out.width; ++x) {
            const Tap& t = tx[static_cast<std::size_t>(x)];
            glm::vec4 sum(0.0f);
            for (std::size_t k = 0; k < t.weights.size(); ++k)
                sum += t.weights[k] * src[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(t.first) + k];
            rows[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)] = sum;
        }
    out.texels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    for (int y = 0; y < out.height; ++y) {
        const Tap& t = ty[static_cast<std::size_t>(y)];
        for (int x = 0; x < out.width; ++x) {
            glm::vec4 sum(0.0f);
            for (std::size_t k = 0; k < t.weights.size(); ++k)
                sum += t.weights[k] * rows[(static_cast<std::size_t>(t.first) + k) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)];
            out.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x)] = sum;
        }
    }
    return out;
}

}  // namespace

void build_mip_chain(Texture& tex) {
    tex.mips.clear();
    int w = tex.width, h = tex.height;
    const glm::vec4* src = tex.texels.data();
    while ((w > 1 || h > 1) && w > 0 && h > 0) {
        tex.mips.push_back(reduce(src, w, h));
        w = tex.mips.back().width, h = tex.mips.back().height;
        src = tex.mips.back().texels.data();
    }
}

}  // namespace tessera
