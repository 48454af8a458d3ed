#pragma once
// Monte Carlo building blocks shared by the ground-truth AO and the path tracer: a basis
// around a normal and per-pixel random streams (the hemisphere sampling is in ao_estimator.hpp).
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "core/rng.hpp"

namespace tessera::reference {

inline constexpr float kPi = 3.14159265358979f;

// An orthonormal basis (t, b, n) around unit n (Duff et al. 2017, JCGT 6(1)): no branch
// on n's direction, no NaN for any unit n.
struct Frame {
    glm::vec3 t, b, n;
    explicit Frame(const glm::vec3& normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float c = n.x * n.y * a;
        t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
        b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
    }
    glm::vec3 to_world(const glm::vec3& v) const { return t * v.x + b * v.y + n * v.z; }
};

// Every pixel draws from its own PCG32 stream, so its estimate is the same whichever thread
// computes it and in whatever order (bit-identical images for any --threads).
inline Pcg32 pixel_rng(std::uint64_t seed, int x, int y, int width) {
    const auto pixel = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) + static_cast<std::uint64_t>(x);
    return Pcg32(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull, pixel);
}

}  // namespace tessera::reference
