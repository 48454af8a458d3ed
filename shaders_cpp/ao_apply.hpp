#pragma once
// Where the blurred AO darkens the deferred lighting (--ao-apply).
namespace tessera::shaders {

enum class AoApply {
    // AO estimates how much of the *ambient* light (a uniform sky) reaches a point, so only
    // the ambient term is darkened: ambient x albedo x AO + direct + emission (LearnOpenGL,
    // Chapman 2013). Direct light is occluded by shadows, not by AO.
    Ambient,
    // The lecture's last step, "multiply the final SSAO map by the final deferred lighting
    // result": (ambient x albedo + direct + emission) x AO. Darkens direct light and emission
    // too, which is physically wrong, but it is what the slides (and many engines) do.
    All,
};

}  // namespace tessera::shaders
