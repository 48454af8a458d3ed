#pragma once
// Stage 2b, the state-of-the-art alternative: ground-truth ambient occlusion (GTAO, Jimenez,
// Wu, Pesce, Jarabo 2016, "Practical Realtime Strategies for Accurate Indirect Occlusion").
// Instead of testing random points against the depth buffer, it walks the depth buffer along
// a few screen-space directions ("slices"), finds the highest horizon on each side, and
// integrates the cosine-weighted visible arc between the two horizons in closed form. The
// result estimates the same quantity as the cosine-weighted ray-traced reference.
#include "core/image.hpp"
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
    int pixel_step = 1;   // as SsaoUniforms::pixel_step
};

// The slice and step counts for a budget of `samples` depth taps (slices x 2 x steps).
void gtao_budget(int samples, int& slices, int& steps);

float gtao_fragment(int x, int y, const GtaoInputs& in, const GtaoUniforms& u);

}  // namespace tessera::shaders
