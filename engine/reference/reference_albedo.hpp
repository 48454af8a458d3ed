#pragma once
// Ground-truth albedo, for the texture-filtering table (docs/error-vs-runtime.md): each pixel's
// base colour averaged over n x n stratified rays across the pixel, every ray reading the
// texture unfiltered at its own hit (level 0, the magnification filter: the texture as its
// image defines it). That average is the texture integrated over the pixel's true footprint
// with a box filter, which is what mip-mapping and anisotropic filtering approximate.
#include <cstdint>

#include "core/image.hpp"
#include "core/thread_pool.hpp"
#include "pipeline/frame.hpp"
#include "reference/ray_scene.hpp"

namespace tessera::reference {

struct ReferenceAlbedoSettings {
    int per_axis = 16;  // rays per pixel = per_axis^2, one in each cell of a per_axis x per_axis grid
    std::uint64_t seed = 1;
};

// Linear RGB; a pixel is the mean over the rays that hit something (the G-buffer stores the
// surface's colour, not its coverage), 0 where none does (the G-buffer's clear value).
ImageRGB32F reference_albedo(const RayScene& rays, const FrameCamera& camera, int width, int height,
                             const ReferenceAlbedoSettings& settings, ThreadPool& pool);

}  // namespace tessera::reference
