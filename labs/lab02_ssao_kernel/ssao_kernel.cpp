// Lab 2: the SSAO sample kernel and the noise texture, built once on the CPU. Edit this file
// only; see README.md in this folder.
#include "shaders_cpp/ssao_kernel.hpp"

#include <glm/geometric.hpp>

#include "core/rng.hpp"

namespace tessera::shaders {
namespace {

float lerp(float a, float b, float t) { return a + t * (b - a); }

glm::vec3 kernel_sample(Pcg32& rng, int i, int n, KernelShape shape) {
    // TODO 1: draw x and y in [-1, 1] and z in [0, 1] (for KernelShape::Sphere: z in [-1, 1]),
    // in that order, with rng.next_float() (uniform in [0, 1)).
    // TODO 2: normalise the vector (a zero vector becomes (0, 0, 1)), then scale it by a
    // fourth random number in [0, 1).
    // TODO 3: unless the shape is Unbiased, pull the sample towards the centre: scale it by
    // lerp(0.1, 1, (i / n)^2).
    (void)rng, (void)i, (void)n, (void)shape, (void)lerp;
    return glm::vec3(0.0f);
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
    // TODO 4: fill the 16 texels with random rotation vectors about tangent-space Z:
    // (x, y, 0) with x, y in [-1, 1], drawn x then y for texel 0, 1, 2, ...
    for (auto& v : noise) v = glm::vec3(1.0f, 0.0f, 0.0f);
    return noise;
}

NoiseTexture make_constant_noise() {
    NoiseTexture noise{};
    noise.fill(glm::vec3(1.0f, 0.0f, 0.0f));
    return noise;
}

}  // namespace tessera::shaders
