#pragma once
// Stage 2b, the state-of-the-art alternative: ground-truth ambient occlusion (GTAO, Jimenez,
// Wu, Pesce, Jarabo 2016, "Practical Realtime Strategies for Accurate Indirect Occlusion").
// Instead of testing random points against the depth buffer, it walks the depth buffer along
// a few screen-space directions ("slices"), finds the highest horizon on each side, and
// integrates the cosine-weighted visible arc between the two horizons in closed form. The
// result estimates the same quantity as the cosine-weighted ray-traced reference.
#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera::shaders {

struct GtaoInputs {
    const ImageRGBA32F& position;  // view space xyz, w = 1 where covered
    const ImageRGB32F& normal;     // view space, unit length
};

struct GtaoUniforms {
    const NoiseTexture* noise = nullptr;  // rotates the slices and jitters the steps per pixel
    glm::mat4 projection{1.0f};
    float radius = 0.1f;  // scene units: occluders farther than this do not count
    int slices = 2;       // directions per pixel (each walked both ways)
    int steps = 4;        // depth taps per side of a slice
};

// The slice and step counts for a budget of `samples` depth taps (slices x 2 x steps).
void gtao_budget(int samples, int& slices, int& steps);

// The AO of one invocation (one pixel, or W pixels of a row), and the shader over a block of
// the AO grid (block.step 2: half resolution).
template <class Float>
Float gtao_fragment(const Invocation<Float>& inv, const GtaoInputs& in, const GtaoUniforms& u);
template <class Float>
void gtao_block(const Block& block, const GtaoInputs& in, const GtaoUniforms& u, ImageR32F& out);

// One pixel (x, y) = cell (i, j) * step, through the scalar instantiation.
inline float gtao_at(int i, int j, const GtaoInputs& in, const GtaoUniforms& u, int step = 1) {
    return gtao_fragment<float>(Invocation<float>{i, j, step, 1}, in, u);
}

}  // namespace tessera::shaders
