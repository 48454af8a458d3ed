#pragma once
// Stage 2b, per pixel: screen-space ambient occlusion with a normal-oriented hemisphere
// (Chapman 2013; LearnOpenGL "SSAO", ssao.fs). Reads the G-buffer's view-space position and
// normal; writes AO in [0, 1], 1 = unoccluded.
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera::shaders {

struct SsaoUniforms {
    const std::vector<glm::vec3>* kernel = nullptr;
    const NoiseTexture* noise = nullptr;
    glm::mat4 projection{1.0f};
    float radius = 0.5f;   // scene units (metres)
    float bias = 0.025f;   // scene units
    float center_offset = 0.0f;  // fraction of the distance to move P toward the camera
    int pixel_step = 1;          // 1 at full resolution; 2 when AO is computed at every other pixel
};

struct SsaoInputs {
    const ImageRGBA32F& position;  // view space xyz, w = 1 where covered
    const ImageRGB32F& normal;     // view space, unit length
};

// Builds the tangent-to-view rotation from the surface normal and a noise vector by
// Gram-Schmidt. When the noise vector is (nearly) parallel to the normal, any vector
// perpendicular to the normal is used instead, so the basis is never NaN.
glm::mat3 ssao_tbn(const glm::vec3& normal, const glm::vec3& noise);

float ssao_fragment(int x, int y, const SsaoInputs& in, const SsaoUniforms& u);

}  // namespace tessera::shaders
