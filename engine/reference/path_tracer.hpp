#pragma once
// A unidirectional path tracer: the lecture's "for each pixel fire a ray, bounce, accumulate,
// until it expires or hits the light", with next-event estimation (a shadow ray to a light at
// every bounce) and Russian roulette (pbrt-v4 13.x). Surfaces are what the G-buffer shader
// makes of their materials (reference/surface.hpp): Lambertian for scenes of rough
// dielectrics, glTF's metallic-roughness BRDF otherwise, bounced by sampling a mixture of its
// cosine-distributed diffuse lobe and its GGX lobe; alpha MASK cut-outs let rays through and
// BLEND surfaces with probability 1 - alpha.
// It is the realistic, slow reference the deferred pipeline's final image is measured against.
#include <cstdint>

#include "core/image.hpp"
#include "core/thread_pool.hpp"
#include "pipeline/frame.hpp"
#include "reference/ray_scene.hpp"

namespace tessera::reference {

enum class PathLights {
    Auto,      // Area if the scene has emissive triangles, else Punctual
    Area,      // emissive triangles are the lights (Mitsuba's Cornell box); punctual lights ignored
    Punctual,  // the lights the deferred pipeline shades with (KHR_lights_punctual, or its
               // headlight); emissive surfaces are seen but light nothing, as in the deferred pass
};

struct PathTraceSettings {
    int spp = 64;          // paths per pixel, all through the pixel centre (as the rasterizer samples)
    int max_depth = 64;    // bounces; Russian roulette ends most paths long before
    PathLights lights = PathLights::Auto;
    // Radiance of a uniform sky that lights every bounce ray that escapes (camera rays that
    // escape stay black, as the deferred background). Equal to --ambient, it is the light the
    // deferred ambient x AO term stands for. For a scene lit by glTF's BRDF the sky is the
    // deferred pass's: 1.5 x this above the horizon and 0.5 x below.
    float environment = 0.0f;
    std::uint64_t seed = 1;
};

// Linear radiance per pixel (the units of the deferred `lighting` buffer: W/(sr m^2)).
ImageRGB32F path_trace(const RayScene& rays, const FrameCamera& camera, int width, int height,
                       const PathTraceSettings& settings, ThreadPool& pool);

}  // namespace tessera::reference
