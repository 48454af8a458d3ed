#pragma once
// Stage 2b, the method built to converge to the ground truth: ray-marched ambient occlusion.
// The lecture's SSAO tests random *points* in a hemisphere's volume against the depth buffer,
// which estimates something other than the AO integral (docs/error-vs-runtime.md, "What each
// method converges to"). This shader estimates the integral itself, as the ray-traced truth
// does: rays in cosine-distributed directions about the normal, each marched out to the
// radius through the depth buffer; a ray is blocked when one of its points lies behind a
// surface the depth buffer holds, by less than that surface's assumed thickness. The share of
// rays that get through is the AO. With enough rays and steps it converges to the cosine-
// weighted AO within the radius of what the depth buffer sees (each visible surface taken to
// be `thickness` deep): the visible-occluder truth, up to the thickness model.
#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera::shaders {

// The noise texture's rotations as (cos, sin) about the normal, one per texel: (x, y) / |(x, y)|,
// and no turn, (1, 0), for a zero vector. Made once per frame, not once per pixel.
using RotationTexture = std::array<glm::vec2, kNoiseSize * kNoiseSize>;
RotationTexture make_raymarch_rotations(const NoiseTexture& noise);

struct RayMarchUniforms {
    const std::vector<glm::vec3>* directions = nullptr;  // unit, tangent space, cosine-distributed
    const RotationTexture* rotations = nullptr;          // turns the directions per pixel
    glm::mat4 projection{1.0f};
    float radius = 0.1f;     // scene units: how far each ray is marched (the truth's radius)
    float bias = 0.0025f;    // scene units: the origin's lift off the surface, and the depth test's margin
    float thickness = 0.1f;  // scene units: how deep a surface in the depth buffer is taken to be
    int steps = 4;           // depth taps per ray
};

// The rays and steps for a budget of `samples` depth taps: steps the largest power of two at
// most sqrt(samples), rays the rest (more rays than steps: rays carry the variance).
void raymarch_budget(int samples, int& rays, int& steps);

// `rays` unit directions in the +Z hemisphere with density cos(theta) / pi, stratified: point
// i of a Fibonacci spiral on the unit disc (radius sqrt((i + 1/2) / n), golden-angle turns),
// lifted to the hemisphere (Malley's method). Deterministic; the noise rotates it per pixel.
std::vector<glm::vec3> make_raymarch_directions(int rays);

// The AO of one invocation (one pixel, or W pixels of a row), and the shader over a block of
// the AO grid (block.step 2: half resolution). Reads SsaoInputs as the kernel SSAO does.
template <class Float>
Float raymarch_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const RayMarchUniforms& u);
template <class Float>
void raymarch_block(const Block& block, const SsaoInputs& in, const RayMarchUniforms& u, ImageR32F& out);

inline float raymarch_at(int i, int j, const SsaoInputs& in, const RayMarchUniforms& u, int step = 1) {
    return raymarch_fragment<float>(Invocation<float>{i, j, step, 1}, in, u);
}

}  // namespace tessera::shaders
