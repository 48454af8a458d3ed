#include "reference/ao_estimator.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "reference/sampling.hpp"

namespace tessera::reference {

glm::vec3 cosine_hemisphere(float u1, float u2) {
    // Malley: a uniform point on the unit disc, lifted to the hemisphere.
    const float r = std::sqrt(u1), phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::fmax(0.0f, 1.0f - u1))};
}

glm::vec3 uniform_hemisphere(float u1, float u2) {
    // z = cos(theta) uniform in [0, 1] gives equal solid angle per dz (Archimedes).
    const float z = u1, r = std::sqrt(std::fmax(0.0f, 1.0f - z * z)), phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

AoEstimate estimate_ao(const Occluders& rays, const glm::vec3& origin, const glm::vec3& shading_normal,
                       const glm::vec3& geometric_normal, const ReferenceAoSettings& s, Pcg32& rng) {
    const Frame frame(shading_normal);
    int open = 0;
    for (int i = 0; i < s.rays; ++i) {
        const float u1 = rng.next_float(), u2 = rng.next_float();
        const glm::vec3 local = s.weighting == AoWeighting::Cosine ? cosine_hemisphere(u1, u2) : uniform_hemisphere(u1, u2);
        const glm::vec3 dir = frame.to_world(local);
        // A direction into the geometric surface (possible where the shading normal tilts
        // away from it) is blocked by the surface itself.
        if (glm::dot(dir, geometric_normal) <= 0.0f) continue;
        if (!rays.occluded(origin, dir, 0.0f, s.radius)) ++open;
    }
    const float n = static_cast<float>(s.rays);
    const float p = static_cast<float>(open) / n;
    // A Bernoulli mean's standard error, from the unbiased sample variance.
    return {p, s.rays > 1 ? std::sqrt(p * (1.0f - p) / (n - 1.0f)) : 1.0f};
}

}  // namespace tessera::reference
