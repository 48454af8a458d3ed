#pragma once
// Stage 2a, on the CPU, once per frame: the SSAO sample kernel and the noise texture
// (Chapman 2013, "SSAO Tutorial"; LearnOpenGL "SSAO").
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace tessera::shaders {

enum class KernelShape {
    Biased,   // lerp(0.1, 1, (i/N)^2) pulls samples toward the centre, where they matter most
    Unbiased, // scale by random(0, 1) only, no centre bias. (Not uniform in direction: the
              // directions are normalised points of a box, denser towards its corners.)
    Sphere,   // the lecture's first method (Crytek 2007): a full sphere, z in [-1, 1], centre-
              // biased as Biased. About half
              // its samples lie below the surface and read as occluded, so a flat open wall
              // gets AO ~ 0.5: the waste the normal-oriented hemisphere removes.
};

// N samples in the +Z hemisphere of tangent space: x, y in [-1, 1], z in [0, 1], normalised,
// scaled by random(0, 1), then (Biased) by lerp(0.1, 1, (i/N)^2). Random numbers are drawn
// from PCG32(seed, stream 54) in this order: x, y, z, scale for sample 0, 1, ...; the noise
// texture draws after the kernel, so both are the same for a given seed everywhere.
std::vector<glm::vec3> make_ssao_kernel(int samples, KernelShape shape, std::uint64_t seed);

// A 4x4 tiling texture of random rotation vectors about tangent-space Z: (x, y, 0) with
// x, y in [-1, 1]. Texel (i % 4, i / 4) = entry i, drawn after the kernel's numbers.
constexpr int kNoiseSize = 4;
using NoiseTexture = std::array<glm::vec3, kNoiseSize * kNoiseSize>;
NoiseTexture make_ssao_noise(int kernel_samples, std::uint64_t seed);
// No noise: every texel the same rotation (1, 0, 0), so every pixel uses the same kernel
// orientation and the sampling pattern shows as banding instead of blur-able noise.
NoiseTexture make_constant_noise();

}  // namespace tessera::shaders
