#pragma once
// The occluders a depth buffer can know about: the scene's surfaces that the camera sees inside
// its image. Tracing AO rays against these alone, and against the whole scene, splits a screen
// space method's bias in two (docs/error-vs-runtime.md, "Where the bias comes from"):
//   screen-space blindness -- the whole-scene AO minus this one: occluders hidden behind other
//                             surfaces or outside the image, which no depth buffer holds;
//   estimand mismatch      -- a method's converged estimate minus this one: what it computes
//                             differently from the AO integral, with the same information.
// The depth buffer is taken at infinite resolution (a point is seen when the first surface
// along the camera's ray to it is that point), so the split does not depend on the image size.
#include "pipeline/frame.hpp"
#include "reference/ray_scene.hpp"

namespace tessera::reference {

class VisibleOccluders : public Occluders {
public:
    VisibleOccluders(const RayScene& scene, const FrameCamera& camera);

    // Whether a surface the camera sees lies along origin + t dir, t in (tnear, tfar): the ray
    // passes through surfaces hidden from the camera (up to kMaxHits of them) as if they were
    // not there.
    bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const override;

    // Whether the camera sees this world-space surface point: inside the image and the depth
    // range, and the first surface along the camera's ray to it.
    bool seen(const glm::vec3& point) const;

    static constexpr int kMaxHits = 32;

private:
    const RayScene& scene_;
    FrameCamera camera_;
    glm::dmat4 to_world_;
    bool orthographic_;
};

}  // namespace tessera::reference
