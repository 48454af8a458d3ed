#pragma once
// What a ray sees where it hits: the material's colours at that point, for the ray-traced
// references (the path tracer, the supersampled albedo). Textures are read at the hit's
// exact UV, at level 0: a ray samples a point, and many rays per pixel do the filtering.
#include <glm/vec3.hpp>

#include "reference/ray_scene.hpp"
#include "scene/scene.hpp"

namespace tessera::reference {

struct Surface {
    glm::vec3 albedo{1.0f}, emission{0.0f};
    bool double_sided = false;
};

Surface surface_at(const Scene& scene, const RayHit& hit);

}  // namespace tessera::reference
