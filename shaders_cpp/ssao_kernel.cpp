#include "shaders_cpp/ssao_kernel.hpp"

#include <glm/geometric.hpp>

#include "core/rng.hpp"

namespace tessera::shaders {
namespace {

float lerp(float a, float b, float t) { return a + t * (b - a); }

glm::vec3 kernel_sample(Pcg32& rng, int i, int n, KernelShape shape) {
    // A random point in the box [-1,1] x [-1,1] x [0,1]: above the surface only
    // (or, for the full-sphere kernel, [-1,1]^3).
    const float x = rng.next_float() * 2.0f - 1.0f;
    const float y = rng.next_float() * 2.0f - 1.0f;
    const float z = shape == KernelShape::Sphere ? rng.next_float() * 2.0f - 1.0f : rng.next_float();
    const float random_length = rng.next_float();
    glm::vec3 sample(x, y, z);
    const float len = glm::length(sample);
    // Normalising puts it on the hemisphere (a zero vector, probability 2^-72, becomes +Z).
    sample = len > 0.0f ? sample / len : glm::vec3(0.0f, 0.0f, 1.0f);
    sample *= random_length;  // ... and a random length puts it inside.
    if (shape != KernelShape::Unbiased) {
        const float t = static_cast<float>(i) / static_cast<float>(n);
        sample *= lerp(0.1f, 1.0f, t * t);
    }
    return sample;
}

}  // namespace

std::vector<glm::vec3> make_ssao_kernel(int samples, KernelShape shape, std::uint64_t seed) {
    Pcg32 rng(seed);
    std::vector<glm::vec3> kernel;
    kernel.reserve(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) kernel.push_back(kernel_sample(rng, i, samples, shape));
    return kernel;
}

NoiseTexture make_ssao_noise(int kernel_samples, std::uint64_t seed) {
    Pcg32 rng(seed);
    for (int i = 0; i < 4 * kernel_samples; ++i) rng.next_u32();  // skip the kernel's numbers
    NoiseTexture noise{};
    for (auto& v : noise) {
        const float x = rng.next_float() * 2.0f - 1.0f;
        const float y = rng.next_float() * 2.0f - 1.0f;
        v = glm::vec3(x, y, 0.0f);
    }
    return noise;
}

NoiseTexture make_constant_noise() {
    NoiseTexture noise{};
    noise.fill(glm::vec3(1.0f, 0.0f, 0.0f));
    return noise;
}

}  // namespace tessera::shaders
