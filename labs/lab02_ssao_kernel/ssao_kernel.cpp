// Lab 2: the SSAO sample kernel and the noise texture, built once on the CPU. Edit this file
// only; see README.md in this folder.
#include "shaders_cpp/ssao_kernel.hpp"

#include <glm/geometric.hpp>

#include "core/rng.hpp"

namespace tessera::shaders {
namespace {

float lerp(float a, float b, float t) { return a + t * (b - a); }

glm::vec3 kernel_sample(Pcg32& rng, int i, int n, KernelShape shape) {
    // TODO 1: sample i of n, a point inside the unit hemisphere above the surface (tangent
    // space, +Z along the normal), or inside the unit sphere for KernelShape::Sphere: the
    // lecture's recipe, README "Background", steps 1-3. It takes exactly four numbers from
    // rng.next_float() (uniform in [0, 1)), in the README's order, so that the kernel equals
    // the reference's. A direction that cannot be normalised becomes +Z, never NaN.
    // TODO 2: unless the shape is KernelShape::Unbiased, the centre bias of step 4: later
    // samples (larger i) lie farther out, the first ones close to P. lerp() is given.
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
    // TODO 3: the 16 texels, each a random rotation vector about tangent-space Z (README,
    // "Background"): in the tangent plane, each component uniform over the same range as the
    // kernel's x and y. Two numbers per texel, texel 0 first, in the README's order.
    for (auto& v : noise) v = glm::vec3(1.0f, 0.0f, 0.0f);
    return noise;
}

NoiseTexture make_constant_noise() {
    NoiseTexture noise{};
    noise.fill(glm::vec3(1.0f, 0.0f, 0.0f));
    return noise;
}

}  // namespace tessera::shaders
