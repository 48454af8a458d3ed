#pragma once
// Ground-truth ambient occlusion by ray tracing the G-buffer's surface points: what SSAO
// approximates from the depth buffer alone. Two estimands (docs/error-vs-runtime.md):
//   cosine  -- AO = (1/pi) ∫ V(w) cos(theta) dw over the hemisphere of the normal, V = 1 if
//              no surface lies within `radius` along w. This is exactly the factor by which
//              occlusion scales light from a uniform sky, so it is what the lighting's
//              ambient x AO term should be.
//   uniform -- obscurance with a step falloff: the fraction of hemisphere directions (all
//              weighted alike) that escape within `radius`. It counts grazing directions as
//              much as steep ones, so it reads darker than the cosine-weighted AO.
#include <cstdint>

#include <glm/vec2.hpp>

#include "core/image.hpp"
#include "core/thread_pool.hpp"
#include "pipeline/frame.hpp"
#include "reference/ray_scene.hpp"

namespace tessera::reference {

enum class AoWeighting { Cosine, Uniform };

// Which surfaces block a ray: all of the scene (the ground truth), or only those the camera
// sees inside its image (reference/visible_occluders.hpp: what any depth buffer could hold).
enum class AoOccluders { All, Visible };

struct ReferenceAoSettings {
    int rays = 256;
    float radius = 0.1f;  // scene units, as SsaoSettings::radius
    AoWeighting weighting = AoWeighting::Cosine;
    std::uint64_t seed = 1;
};

// x = AO in [0, 1] (1 = unoccluded), y = its standard error, per pixel; background (1, 0).
using AoImage = Image<glm::vec2>;

// For every pixel the G-buffer covers: from the surface point, offset along the geometric
// normal, `rays` rays bounded by the radius, blocked by `occluders`.
AoImage reference_ao(const RayScene& rays, const ImageRGBA32F& view_position, const ImageRGB32F& view_normal,
                     const FrameCamera& camera, const ReferenceAoSettings& settings, ThreadPool& pool,
                     AoOccluders occluders = AoOccluders::All);

// The world-space surface point behind one G-buffer pixel and its normals, from the view-space
// G-buffer and the camera (in double, so far-from-origin scenes keep their precision).
struct SurfacePoint {
    glm::vec3 position, geometric_normal, shading_normal;
};
SurfacePoint surface_point(const RayScene& rays, const glm::vec3& view_position, const glm::vec3& view_normal,
                           const FrameCamera& camera);

}  // namespace tessera::reference
