// Lab 7: the ray-traced ground truth for ambient occlusion. Edit this file only; see README.md
// in this folder.
#include "reference/ao_estimator.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "reference/sampling.hpp"

namespace tessera::reference {

glm::vec3 cosine_hemisphere(float u1, float u2) {
    // TODO 1: Malley's method. A uniform point on the unit disc, r = sqrt(u1), phi = 2 pi u2,
    // lifted straight up onto the hemisphere: z = sqrt(1 - r^2). Its pdf is cos(theta) / pi.
    (void)u1, (void)u2;
    return {0.0f, 0.0f, 1.0f};
}

glm::vec3 uniform_hemisphere(float u1, float u2) {
    // TODO 2: z = u1 (equal solid angle per dz), r = sqrt(1 - z^2), phi = 2 pi u2. pdf 1 / (2 pi).
    (void)u1, (void)u2;
    return {0.0f, 0.0f, 1.0f};
}

AoEstimate estimate_ao(const RayScene& rays, const glm::vec3& origin, const glm::vec3& shading_normal,
                       const glm::vec3& geometric_normal, const ReferenceAoSettings& s, Pcg32& rng) {
    // TODO 3: settings.rays times: draw u1 then u2 (rng.next_float()), a direction from
    // cosine_hemisphere or uniform_hemisphere (settings.weighting) turned onto the normal with
    // Frame(shading_normal).to_world(...). A direction with dot(dir, geometric_normal) <= 0 is
    // blocked by the surface itself; otherwise it is open if
    // !rays.occluded(origin, dir, 0, settings.radius).
    // TODO 4: AO = open / rays; its standard error sqrt(AO (1 - AO) / (rays - 1)).
    (void)rays, (void)origin, (void)shading_normal, (void)geometric_normal, (void)s, (void)rng;
    return {1.0f, 0.0f};
}

}  // namespace tessera::reference
