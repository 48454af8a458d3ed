#pragma once
// What a ray sees where it hits: the material at that point, for the ray-traced references
// (the path tracer, the supersampled albedo). It is the G-buffer fragment shader itself, run
// at the hit with zero UV derivatives: textures are read at the hit's exact UV at level 0 (a
// ray samples a point, and many rays per pixel do the filtering), normal maps bend the normal
// as in the raster, and alpha is the same alpha.
#include <glm/vec3.hpp>

#include "reference/ray_scene.hpp"
#include "scene/scene.hpp"

namespace tessera::reference {

struct Surface {
    glm::vec3 albedo{1.0f}, emission{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // world space, unit: the shading normal, normal-mapped
    float metallic = 0.0f, roughness = 1.0f;
    float alpha = 1.0f;  // base colour alpha
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;

    // Whether a ray stops here (alpha MASK: where alpha reaches the cutoff; BLEND: with
    // probability alpha, stochastic transparency, whose mean is the "over" operator); `u` is
    // uniform in [0, 1).
    bool stops(float u) const {
        if (alpha_mode == AlphaMode::Mask) return alpha >= alpha_cutoff;
        if (alpha_mode == AlphaMode::Blend) return u < alpha;
        return true;
    }
};

Surface surface_at(const Scene& scene, const RayHit& hit);

}  // namespace tessera::reference
