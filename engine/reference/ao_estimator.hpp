#pragma once
// The ground-truth AO estimator for one surface point, and the hemisphere sampling it uses
// (lab 7 re-implements this file). pbrt-v4, chapter 13: cosine-weighted hemisphere sampling by
// Malley's method; the standard error of a Bernoulli mean.
#include <glm/vec3.hpp>

#include "core/rng.hpp"
#include "reference/ray_scene.hpp"
#include "reference/reference_ao.hpp"

namespace tessera::reference {

// A direction in the +Z hemisphere with pdf cos(theta) / pi, from two uniform numbers in [0, 1).
glm::vec3 cosine_hemisphere(float u1, float u2);
// A direction in the +Z hemisphere with pdf 1 / (2 pi).
glm::vec3 uniform_hemisphere(float u1, float u2);

struct AoEstimate {
    float ao = 1.0f;      // fraction of rays that escape, in [0, 1]
    float stderr_ = 0.0f; // its standard error
};

// `settings.rays` rays from `origin` (already lifted off the surface) over the hemisphere of
// the shading normal, bounded by `settings.radius`, drawing from `rng`. A direction below the
// geometric surface counts as blocked.
AoEstimate estimate_ao(const Occluders& rays, const glm::vec3& origin, const glm::vec3& shading_normal,
                       const glm::vec3& geometric_normal, const ReferenceAoSettings& settings, Pcg32& rng);

}  // namespace tessera::reference
