#include "reference/reference_ao.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "reference/ao_estimator.hpp"
#include "reference/sampling.hpp"
#include "reference/visible_occluders.hpp"

namespace tessera::reference {
namespace {

bool is_orthographic(const glm::mat4& projection) { return projection[2][3] == 0.0f; }

// The offset that lifts a ray origin off its surface: larger than the float rounding of the
// position (2^-21 relative, a few ulps) and far below the AO radius.
float origin_offset(const glm::vec3& p, float radius) {
    const float magnitude = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    return 1e-4f * radius + 5e-7f * magnitude;
}

}  // namespace

SurfacePoint surface_point(const RayScene& rays, const glm::vec3& view_position, const glm::vec3& view_normal,
                           const FrameCamera& camera) {
    const glm::dmat4 to_world = glm::inverse(camera.view_d);
    const glm::vec3 p(to_world * glm::dvec4(view_position, 1.0));
    glm::vec3 n(glm::dmat3(to_world) * glm::dvec3(view_normal));
    n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
    // The geometric normal is not in the G-buffer: find the triangle by tracing the primary ray
    // to the point again (from the eye, or from the image plane for an orthographic camera).
    const glm::vec3 eye_view = is_orthographic(camera.projection) ? glm::vec3(view_position.x, view_position.y, 0.0f)
                                                                  : glm::vec3(0.0f);
    const glm::vec3 eye(to_world * glm::dvec4(eye_view, 1.0));
    const glm::vec3 to_p = p - eye;
    const float dist = glm::length(to_p);
    glm::vec3 ng = n;
    if (dist > 0.0f) {
        const RayHit hit = rays.intersect(eye, to_p / dist, 0.0f, dist * 1.001f + 1e-6f);
        if (hit.hit && std::fabs(hit.t - dist) <= 1e-3f * dist + 1e-5f) ng = hit.geometric_normal;
        if (glm::dot(ng, eye - p) < 0.0f) ng = -ng;  // the side the camera sees
    }
    return {p, ng, n};
}

AoImage reference_ao(const RayScene& rays, const ImageRGBA32F& view_position, const ImageRGB32F& view_normal,
                     const FrameCamera& camera, const ReferenceAoSettings& s, ThreadPool& pool, AoOccluders occluders) {
    const int w = view_position.width(), h = view_position.height();
    const VisibleOccluders visible(rays, camera);
    const Occluders& blockers = occluders == AoOccluders::Visible ? static_cast<const Occluders&>(visible) : rays;
    AoImage out(w, h, glm::vec2(1.0f, 0.0f));
    for_each_pixel(pool, w, h, [&](int x, int y) {
        const glm::vec4 vp = view_position.at(x, y);
        if (vp.w == 0.0f) return;
        const SurfacePoint sp = surface_point(rays, glm::vec3(vp), view_normal.at(x, y), camera);
        const glm::vec3 origin = sp.position + sp.geometric_normal * origin_offset(sp.position, s.radius);
        Pcg32 rng = pixel_rng(s.seed, x, y, w);
        const AoEstimate e = estimate_ao(blockers, origin, sp.shading_normal, sp.geometric_normal, s, rng);
        out.at(x, y) = glm::vec2(e.ao, e.stderr_);
    });
    return out;
}

}  // namespace tessera::reference
