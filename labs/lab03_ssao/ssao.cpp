// Lab 3: the SSAO shader. Edit this file only; see README.md in this folder.
#include "shaders_cpp/ssao.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::shaders {
namespace {

float smoothstep(float edge0, float edge1, float x) {
    const float t = glm::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Given: a unit vector perpendicular to unit n (Duff et al. 2017, JCGT 6(1)), for when the
// noise vector is parallel to the normal and Gram-Schmidt has nothing left.
glm::vec3 any_perpendicular(const glm::vec3& n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
}

}  // namespace

glm::mat3 ssao_tbn(const glm::vec3& normal, const glm::vec3& noise) {
    // TODO 1: Gram-Schmidt. The tangent is the noise vector minus its component along the
    // normal, normalised. If that is (nearly) zero -- noise parallel to the normal -- use
    // any_perpendicular(normal) instead, so the basis is never NaN.
    // TODO 2: the bitangent is normal x tangent. Return mat3(tangent, bitangent, normal).
    (void)noise, (void)any_perpendicular;
    return glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), normal);
}

float ssao_fragment(int x, int y, const SsaoInputs& in, const SsaoUniforms& u) {
    const glm::vec4 frag = in.position.at(x, y);
    if (frag.w == 0.0f) return 1.0f;  // background: nothing to occlude
    const glm::vec3 frag_pos = glm::vec3(frag) * (1.0f - u.center_offset);
    const glm::vec3 normal = in.normal.at(x, y);
    // Given: this pixel's noise vector, from the 4x4 texture tiled over the screen.
    const int noise_x = x / u.pixel_step % kNoiseSize, noise_y = y / u.pixel_step % kNoiseSize;
    const glm::vec3 random_vec = (*u.noise)[static_cast<std::size_t>(noise_y * kNoiseSize + noise_x)];
    const glm::mat3 tbn = ssao_tbn(normal, random_vec);
    // TODO 3: for every kernel sample k in *u.kernel:
    //   a. its view-space position: frag_pos + tbn * k * u.radius;
    //   b. project it: offset = u.projection * vec4(sample, 1); skip it if offset.w <= 0;
    //      divide x and y by w and map NDC [-1, 1] to a pixel (x to the right, y DOWN),
    //      clamped to the image;
    //   c. read the view-space position stored at that pixel; skip background (w == 0);
    //   d. range check: smoothstep(0, 1, radius / |frag_pos.z - scene.z|);
    //   e. occluded when scene.z >= sample.z + u.bias (view-space z grows towards the camera):
    //      add 1 x range to the occlusion.
    // TODO 4: return 1 - occlusion / number of samples (1 = unoccluded).
    (void)tbn, (void)frag_pos, (void)smoothstep, (void)in, (void)u;
    return 1.0f;
}

}  // namespace tessera::shaders
