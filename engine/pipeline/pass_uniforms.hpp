#pragma once
// The uniforms the passes give their shaders, defined once for the pass and for `tessera
// trace`, which re-runs a shader for one pixel and must see what the frame's shader saw.
// (The lighting pass's lights: lighting_uniforms, pipeline/view_lights.hpp.)
#include "pipeline/frame.hpp"
#include "shaders_cpp/blur.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "shaders_cpp/lighting.hpp"
#include "shaders_cpp/ssao.hpp"

namespace tessera {

// A texture bound with the sampler the frame reads it through: its own, or --texture-filter's
// in its place, with --anisotropy.
shaders::TextureBinding texture_binding(const Texture& tex, const RenderSettings& settings);

// The BRDF every pixel of the frame is lit with (--brdf; auto: by the scene's materials).
shaders::BrdfModel frame_brdf(const Scene& scene, const RenderSettings& settings);

// A material's part of the G-buffer uniforms: factors, the textures bound (only with UVs; the
// normal map only with tangents; the metallic-roughness texture only when `brdf` reads it),
// alpha. The ray-traced references run the G-buffer fragment shader with these at each hit.
shaders::GBufferUniforms material_uniforms(const Scene& scene, const RenderSettings& settings, const Material& material, bool has_uv,
                                           bool has_tangents, shaders::BrdfModel brdf);

// A draw's: its material's, and its transforms. `brdf` is the frame's (frame_brdf, computed
// once per frame: it looks at every draw).
shaders::GBufferUniforms gbuffer_draw_uniforms(const Scene& scene, const RenderSettings& settings, const FrameCamera& camera,
                                               const MeshInstance& instance, shaders::BrdfModel brdf);

// The kernel SSAO's: the frame's kernel and noise, the camera's projection, the settings.
shaders::SsaoUniforms ssao_uniforms(const FrameBuffers& buffers, const FrameCamera& camera, const RenderSettings& settings);

// The blur's: box or bilateral, and the bilateral's depth scale (half the SSAO radius).
shaders::BlurUniforms blur_uniforms(const RenderSettings& settings);

// The AO the lighting reads: blurred if there is a blur, raw otherwise; none without SSAO. By
// name ("ssao_blur", "ssao" or null, for the pass's declared inputs) and as the buffer.
const char* lighting_ao_name(const RenderSettings& settings);
const ImageR32F* lighting_ao(const FrameBuffers& buffers, const RenderSettings& settings);

// The G-buffer images the lighting shader reads (the pass and `tessera trace` alike).
shaders::LightingImages lighting_images(const FrameBuffers& buffers, const RenderSettings& settings);

}  // namespace tessera
