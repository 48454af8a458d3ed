// Lab 7: the ray-traced ground truth for ambient occlusion. Edit this file only; see README.md
// in this folder.
#include "reference/ao_estimator.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "reference/sampling.hpp"

namespace tessera::reference {

glm::vec3 cosine_hemisphere(float u1, float u2) {
    // TODO 1: a unit direction on the hemisphere about +Z with pdf cos(theta) / pi, from two
    // numbers uniform in [0, 1): Malley's method (README, "Importance sampling"; pbrt 4th ed.,
    // 13.6.3). u1 sets the distance from the axis and u2 the angle around it, in that
    // correspondence, so that your rays are the reference's rays.
    (void)u1, (void)u2;
    return {0.0f, 0.0f, 1.0f};
}

glm::vec3 uniform_hemisphere(float u1, float u2) {
    // TODO 2: a unit direction on the hemisphere about +Z with pdf 1 / (2 pi): u1 sets the
    // height above the surface (Archimedes: equal heights cut equal solid angles), u2 the angle
    // around the axis.
    (void)u1, (void)u2;
    return {0.0f, 0.0f, 1.0f};
}

AoEstimate estimate_ao(const Occluders& rays, const glm::vec3& origin, const glm::vec3& shading_normal,
                       const glm::vec3& geometric_normal, const ReferenceAoSettings& s, Pcg32& rng) {
    // TODO 3: the Monte Carlo estimate of the AO integral (README, "Background") with s.rays
    // directions drawn by s.weighting about the shading normal (Frame, in sampling.hpp, turns
    // a local direction onto it). Each ray takes u1, then u2, from rng.next_float(): the
    // reference's order, so the grader can compare pixel by pixel. A ray is open when nothing
    // within s.radius blocks it (rays.occluded); a direction below the geometric surface
    // (possible where the shading normal tilts) is blocked by the surface itself.
    // TODO 4: return the estimate and its standard error (README, "Standard error"); with one
    // ray the error is unknown: report 1.
    (void)rays, (void)origin, (void)shading_normal, (void)geometric_normal, (void)s, (void)rng;
    return {1.0f, 0.0f};
}

}  // namespace tessera::reference
