#pragma once
// Stage 2b, per pixel: screen-space ambient occlusion with a normal-oriented hemisphere
// (Chapman 2013; LearnOpenGL "SSAO", ssao.fs). Reads the G-buffer's view-space position and
// normal and the view-space depth buffer; writes AO in [0, 1], 1 = unoccluded.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera::shaders {

struct SsaoUniforms {
    const std::vector<glm::vec3>* kernel = nullptr;
    const NoiseTexture* noise = nullptr;
    glm::mat4 projection{1.0f};
    float radius = 0.5f;   // scene units (metres)
    float bias = 0.025f;   // scene units
    float center_offset = 0.0f;  // fraction of the distance to move P toward the camera
};

struct SsaoInputs {
    const ImageRGBA32F& position;  // view space xyz, w = 1 where covered
    const ImageRGB32F& normal;     // view space, unit length
    // The depth buffer the samples are compared with, as view-space z (the pass makes it from
    // position: one float per pixel, so a sample's read stays in cache); -infinity where
    // nothing was drawn, which no sample lies behind.
    const ImageR32F& view_depth;
};

// What the shader did for one pixel, step by step, when asked (tessera trace, the viewer):
// the shader itself fills it in, so the trace is the frame's arithmetic, not a re-enactment.
struct SsaoSampleStep {
    glm::vec3 kernel{0.0f}, rotated{0.0f}, view_position{0.0f};
    int pixel_x = -1, pixel_y = -1;  // where it projects; -1 if behind the camera
    float scene_depth = 0.0f;        // view z of the surface stored there
    float range = 0.0f;              // the range-check weight (worked out only where the sample is occluded; 1 elsewhere)
    bool occluded = false;
    const char* note = "";           // why it counts for nothing, when it does
};
struct SsaoTrace {
    glm::vec3 noise{0.0f}, tangent{0.0f}, bitangent{0.0f};
    std::vector<SsaoSampleStep> samples;
    float ao = 1.0f;
};

// The tangent-to-view rotation from the surface normal and a noise vector, by Gram-Schmidt;
// never NaN, whatever the noise vector (columns: tangent, bitangent, normal).
template <class Float>
mat3<Float> ssao_tbn(const vec3<Float>& normal, const vec3<Float>& noise);

// One pixel's tangent-to-view rotation (the scalar instantiation, for tests and graders).
inline glm::mat3 ssao_tbn(const glm::vec3& normal, const glm::vec3& noise) {
    const mat3<float> m = ssao_tbn<float>(vec3<float>(normal), vec3<float>(noise));
    return glm::mat3(glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2]));
}

// The AO of one invocation: one pixel (Float = float) or W pixels of a row. The trace, if
// given, is filled in (one pixel only).
template <class Float>
Float ssao_fragment(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace);

// The AO the frame stores at an invocation's pixels: the shader's where a surface was drawn,
// 1 (unoccluded) on background. Where no lane has a surface the shader is not run at all, as a
// GPU skips the work of a branch that no lane of a warp takes (glref's SSAO shader returns early
// there too; the Cornell box's view is half background). The mask is applied here rather than
// in the shader, so an edit to the shader shows on the same pixels whatever the lane width.
template <class Float>
Float ssao_shade(const Invocation<Float>& inv, const SsaoInputs& in, const SsaoUniforms& u, SsaoTrace* trace);
// Where ssao_shade runs the shader: the lanes whose pixel has a surface.
template <class Float>
MaskOf<Float> ssao_runs(const Invocation<Float>& inv, const SsaoInputs& in);

// AO at pixel (i, j) * step, one pixel, through the scalar instantiation.
inline float ssao_at(int i, int j, const SsaoInputs& in, const SsaoUniforms& u, int step = 1, SsaoTrace* trace = nullptr) {
    return ssao_shade<float>(Invocation<float>{i, j, step, 1}, in, u, trace);
}

// What the depth buffer SsaoInputs::view_depth holds for a G-buffer position texel.
inline float view_depth_texel(const glm::vec4& position) { return position.w == 0.0f ? -__builtin_inff() : position.z; }
inline ImageR32F view_depth_of(const ImageRGBA32F& position) {
    ImageR32F d(position.width(), position.height(), Uninitialized{});
    for (int y = 0; y < position.height(); ++y)
        for (int x = 0; x < position.width(); ++x) d.at(x, y) = view_depth_texel(position.at(x, y));
    return d;
}

// The shader over a block of the AO grid: out(i, j) = AO at pixel (i, j) * block.step, for one
// pixel (Float = float) or simd::F<W> pixels at a time. With a trace, the block must be one
// pixel and Float = float.
template <class Float>
void ssao_block(const Block& block, const SsaoInputs& in, const SsaoUniforms& u, ImageR32F& out, SsaoTrace* trace);

}  // namespace tessera::shaders
