#pragma once
// The texture unit: what GLSL's texture() does between a shader and a texture's texels. Wrap
// modes, nearest and bilinear filtering within a level, the level of detail from the UV
// derivatives, nearest-level and trilinear filtering between levels, and anisotropic
// filtering by several probes along the footprint's long axis (OpenGL 4.6, 8.14;
// EXT_texture_filter_anisotropic). docs/pipeline.md, "Texture filtering", has the rules.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.hpp"

namespace tessera::shaders {

// A texture as a shader sees it: the image with its mip chain, and the sampler it is read
// through (the file's, or the render's --texture-filter and --anisotropy in its place).
struct TextureBinding {
    const Texture* texture = nullptr;
    Sampler sampler;

    TextureBinding() = default;
    TextureBinding(const Texture* t) : texture(t), sampler(t != nullptr ? t->sampler : Sampler{}) {}  // NOLINT: as GLSL binds
    TextureBinding(const Texture* t, const Sampler& s) : texture(t), sampler(s) {}
    explicit operator bool() const { return texture != nullptr; }
};

// Where a pixel's footprint falls in the mip chain: log2 of the texels it spans along its long
// axis (what tells magnification from minification), the level of detail each probe reads
// (the same, less log2 of the probes that share the long axis), how many probes, and the UV
// step from one probe to the next.
struct Footprint {
    float base_lod = 0.0f;
    float lod = 0.0f;
    int probes = 1;
    glm::vec2 probe_step{0.0f};
};

// The footprint of a pixel whose UV changes by duv_dx one pixel right and duv_dy one pixel
// down.
Footprint footprint(const Texture& tex, const Sampler& s, glm::vec2 duv_dx, glm::vec2 duv_dy);

// One mip level read at uv with one filter within it (wrap modes applied at that level's size).
glm::vec4 sample_level(const Texture& tex, const Sampler& s, int level, glm::vec2 uv, Filter filter);

// GLSL textureGrad(sampler, uv, dFdx(uv), dFdy(uv)): the filtered texture at uv.
glm::vec4 texture_grad(const TextureBinding& t, glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy);

// The texture at uv with no footprint: level 0 through the magnification filter, as a ray
// that samples a point of the surface sees it (the ray-traced references).
glm::vec4 texture(const Texture& tex, glm::vec2 uv);

}  // namespace tessera::shaders
