#include "reference/reference_albedo.hpp"

#include <limits>

#include "reference/camera_ray.hpp"
#include "reference/sampling.hpp"
#include "reference/surface.hpp"

namespace tessera::reference {

ImageRGB32F reference_albedo(const RayScene& rays, const FrameCamera& camera, int width, int height,
                             const ReferenceAlbedoSettings& s, ThreadPool& pool) {
    ImageRGB32F out(width, height, glm::vec3(0.0f));
    const CameraRays rays_of(camera, width, height);
    const float cell = 1.0f / static_cast<float>(s.per_axis);
    for_each_pixel(pool, width, height, [&](int x, int y) {
        // Stratified (jittered) sub-pixel positions: the error of a smooth integrand falls as
        // N^-3/4 rather than N^-1/2, and no sub-pixel pattern can alias with the texture's.
        Pcg32 rng = pixel_rng(s.seed, x, y, width);
        glm::dvec3 sum(0.0);
        int hits = 0;
        for (int j = 0; j < s.per_axis; ++j)
            for (int i = 0; i < s.per_axis; ++i) {
                const float px = static_cast<float>(x) + (static_cast<float>(i) + rng.next_float()) * cell;
                const float py = static_cast<float>(y) + (static_cast<float>(j) + rng.next_float()) * cell;
                const CameraRay ray = rays_of.at(px, py);
                const RayHit hit = rays.intersect(ray.origin, ray.direction, ray.tnear, std::numeric_limits<float>::infinity());
                if (!hit.hit) continue;
                sum += glm::dvec3(surface_at(rays.scene(), hit).albedo);
                ++hits;
            }
        if (hits > 0) out.at(x, y) = glm::vec3(sum / static_cast<double>(hits));
    });
    return out;
}

}  // namespace tessera::reference
