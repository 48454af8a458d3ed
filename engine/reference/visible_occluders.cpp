#include "reference/visible_occluders.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace tessera::reference {

VisibleOccluders::VisibleOccluders(const RayScene& scene, const FrameCamera& camera)
    : scene_(scene), camera_(camera), to_world_(glm::inverse(camera.view_d)), orthographic_(camera.projection[2][3] == 0.0f) {}

bool VisibleOccluders::seen(const glm::vec3& point) const {
    const glm::dvec3 view(camera_.view_d * glm::dvec4(glm::dvec3(point), 1.0));
    const double depth = -view.z;
    if (!(depth >= camera_.znear && depth <= camera_.zfar)) return false;  // outside the depth range
    const glm::dvec4 clip = glm::dmat4(camera_.projection) * glm::dvec4(view, 1.0);
    if (!(clip.w > 0.0) || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) return false;  // outside the image
    // The camera's ray to the point: from the eye, or from the image plane when orthographic.
    const glm::dvec3 eye_view = orthographic_ ? glm::dvec3(view.x, view.y, 0.0) : glm::dvec3(0.0);
    const glm::vec3 eye(to_world_ * glm::dvec4(eye_view, 1.0));
    const glm::vec3 to_point = point - eye;
    const float dist = glm::length(to_point);
    if (!(dist > 0.0f)) return true;
    const RayHit first = scene_.intersect(eye, to_point / dist, 0.0f, dist * 1.001f + 1e-6f);
    // The same tolerance surface_point uses to recognise a G-buffer pixel's own triangle.
    return !first.hit || first.t >= dist - (1e-3f * dist + 1e-5f);
}

bool VisibleOccluders::occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const {
    // Past a hidden hit by a step far above float rounding at this distance and far below any
    // AO radius, so the next query does not find the same surface again.
    const float magnitude = std::max({std::fabs(origin.x), std::fabs(origin.y), std::fabs(origin.z)});
    const float step = 1e-5f * tfar + 5e-7f * magnitude;
    float t = tnear;
    for (int i = 0; i < kMaxHits && t < tfar; ++i) {
        const RayHit hit = scene_.intersect(origin, dir, t, tfar);
        if (!hit.hit) return false;
        if (seen(hit.position)) return true;
        t = hit.t + step;
    }
    return false;
}

}  // namespace tessera::reference
