#pragma once
// The ray through a point of the image, as the rasterizer sees that point: NDC from the pixel
// coordinates, then view space by the projection's x and y scales, then world space in
// double (far-from-origin scenes keep their precision). Rays start at the near plane, where
// the rasterizer clips.
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

#include "pipeline/frame.hpp"

namespace tessera::reference {

struct CameraRay {
    glm::vec3 origin, direction;  // world space; direction unit length
    float tnear;                  // the near plane's distance along the ray
};

// The rays of one camera and image size. at(px, py), (px, py) in pixels from the image's
// top-left corner: pixel (x, y)'s centre is (x + 0.5, y + 0.5).
class CameraRays {
public:
    CameraRays(const FrameCamera& camera, int width, int height)
        : to_world_(glm::inverse(camera.view_d)), width_(static_cast<float>(width)), height_(static_cast<float>(height)),
          sx_(camera.projection[0][0]), sy_(camera.projection[1][1]), znear_(camera.znear),
          ortho_(camera.projection[2][3] == 0.0f) {}

    CameraRay at(float px, float py) const {
        const float ndc_x = 2.0f * px / width_ - 1.0f, ndc_y = 1.0f - 2.0f * py / height_;
        const float vx = ndc_x / sx_, vy = ndc_y / sy_;
        if (ortho_)  // parallel rays from the image plane
            return {glm::vec3(to_world_ * glm::dvec4(vx, vy, 0.0, 1.0)),
                    glm::normalize(glm::vec3(glm::dmat3(to_world_) * glm::dvec3(0.0, 0.0, -1.0))), znear_};
        const glm::vec3 v(vx, vy, -1.0f);
        return {glm::vec3(to_world_ * glm::dvec4(0.0, 0.0, 0.0, 1.0)), glm::normalize(glm::vec3(glm::dmat3(to_world_) * glm::dvec3(v))),
                znear_ * glm::length(v)};
    }

private:
    glm::dmat4 to_world_;
    float width_, height_, sx_, sy_, znear_;
    bool ortho_;
};

}  // namespace tessera::reference
