#pragma once
// The G-buffer shaders' uniforms for one mesh instance: one definition for the geometry pass
// and for `tessera trace`, whose fragment history must see the triangles the frame drew.
#include "pipeline/frame.hpp"
#include "shaders_cpp/gbuffer.hpp"

namespace tessera {

shaders::GBufferUniforms gbuffer_draw_uniforms(const Scene& scene, const RenderSettings& settings, const FrameCamera& camera,
                                               const MeshInstance& instance);

}  // namespace tessera
