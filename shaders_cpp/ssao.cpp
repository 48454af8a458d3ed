#include "shaders_cpp/ssao.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::shaders {
namespace {

float smoothstep(float edge0, float edge1, float x) {
    const float t = glm::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// A unit vector perpendicular to unit n (Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited", JCGT 6(1)): continuous and branch-safe for every n.
glm::vec3 any_perpendicular(const glm::vec3& n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
}

}  // namespace

glm::mat3 ssao_tbn(const glm::vec3& normal, const glm::vec3& noise) {
    // Gram-Schmidt: remove from the noise vector its component along the normal.
    glm::vec3 tangent = noise - normal * glm::dot(noise, normal);
    const float len = glm::length(tangent);
    // 1e-4 relative to |noise| keeps the tangent's direction accurate to ~1e-3 rad in float.
    tangent = len > 1e-4f * glm::length(noise) && len > 0.0f ? tangent / len : any_perpendicular(normal);
    const glm::vec3 bitangent = glm::cross(normal, tangent);
    return glm::mat3(tangent, bitangent, normal);
}

float ssao_fragment(int x, int y, const SsaoInputs& in, const SsaoUniforms& u) {
    const glm::vec4 frag = in.position.at(x, y);
    if (frag.w == 0.0f) return 1.0f;  // background: nothing to occlude
    // Optionally pulled toward the eye (at the view-space origin) by a fraction of its distance:
    // at grazing angles the depth buffer's own rounding then no longer occludes the surface
    // (XeGTAO, Intel 2021, "viewspaceZ * 0.99999").
    const glm::vec3 frag_pos = glm::vec3(frag) * (1.0f - u.center_offset);
    const glm::vec3 normal = in.normal.at(x, y);
    // The 4x4 noise texture tiles the screen: each pixel of a 4x4 block rotates the kernel
    // differently, and the blur pass averages the 16 rotations away. (At half resolution it
    // tiles the grid of pixels AO is computed at.)
    const int noise_x = x / u.pixel_step % kNoiseSize, noise_y = y / u.pixel_step % kNoiseSize;
    const glm::vec3 random_vec = (*u.noise)[static_cast<std::size_t>(noise_y * kNoiseSize + noise_x)];
    const glm::mat3 tbn = ssao_tbn(normal, random_vec);

    const int width = in.position.width(), height = in.position.height();
    const auto& kernel = *u.kernel;
    float occlusion = 0.0f;
    for (const glm::vec3& k : kernel) {
        // The sample in view space: the kernel rotated onto the normal's hemisphere.
        const glm::vec3 sample_pos = frag_pos + tbn * k * u.radius;
        // Project it to the screen to find the pixel whose depth it is compared with.
        const glm::vec4 offset = u.projection * glm::vec4(sample_pos, 1.0f);
        if (!(offset.w > 0.0f)) continue;  // behind the camera (radius larger than the depth)
        const float ndc_x = offset.x / offset.w, ndc_y = offset.y / offset.w;
        if (!std::isfinite(ndc_x) || !std::isfinite(ndc_y)) continue;
        const int sx = static_cast<int>(std::floor(glm::clamp((ndc_x * 0.5f + 0.5f) * width, 0.0f, width - 1.0f)));
        const int sy = static_cast<int>(std::floor(glm::clamp((0.5f - ndc_y * 0.5f) * height, 0.0f, height - 1.0f)));
        const glm::vec4 scene = in.position.at(sx, sy);
        if (scene.w == 0.0f) continue;  // background there: it occludes nothing
        const float sample_depth = scene.z;
        // Occluded when the surface seen at that pixel is in front of the sample (view space
        // z grows toward the camera). The range check fades out occluders much farther away
        // than the radius, which would otherwise darken silhouettes (halos).
        const float range = smoothstep(0.0f, 1.0f, u.radius / std::fmax(std::fabs(frag_pos.z - sample_depth), 1e-30f));
        occlusion += (sample_depth >= sample_pos.z + u.bias ? 1.0f : 0.0f) * range;
    }
    return 1.0f - occlusion / static_cast<float>(kernel.size());
}

}  // namespace tessera::shaders
