#include "debug/pixel_trace.hpp"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "core/color.hpp"
#include "core/error.hpp"
#include "debug/fragment_history.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/blur.hpp"
#include "shaders_cpp/composite.hpp"
#include "shaders_cpp/lighting.hpp"
#include "shaders_cpp/ssao.hpp"

namespace tessera::debug {
namespace {

// The SSAO shader run once more for this pixel, with a trace: the samples are what the shader
// itself computed (shaders_cpp/ssao.cpp), on the frame's own buffers.
void trace_ssao(const FrameResult& f, const FrameCamera& cam, const RenderSettings& s, PixelTrace& t) {
    const FrameBuffers& b = f.buffers;
    t.ssao_method = ao_method_name(s.ssao.method);
    t.ao_shader = b.ssao->at(t.x, t.y);
    t.ao_traced = t.ao_shader;
    if (!t.covered || s.ssao.method != AoMethod::Kernel) return;
    const int step = s.ssao.half_resolution ? 2 : 1;
    if (step == 2 && (t.x % 2 || t.y % 2)) {
        t.ssao_method += " (half resolution: this pixel's AO is upsampled from its neighbours; trace an even pixel)";
        return;
    }
    const shaders::SsaoUniforms u = ssao_uniforms(b, cam, s);
    const shaders::SsaoInputs in{*b.position, *b.normal, *b.ssao_view_z};
    shaders::SsaoTrace trace;
    shaders::ssao_at(t.x / step, t.y / step, in, u, step, &trace);
    t.noise = trace.noise;
    t.tangent = trace.tangent;
    t.bitangent = trace.bitangent;
    for (const shaders::SsaoSampleStep& k : trace.samples)
        t.samples.push_back({k.kernel, k.rotated, k.view_position, k.pixel_x, k.pixel_y, k.scene_depth, k.range, k.occluded, k.note});
    t.ao_traced = trace.ao;
    // The frame ran the lane instantiation; the trace, the scalar one. They are one source, so
    // a difference here is a bug in the engine's loads or dispatch, not in the shader.
    if (t.ao_traced != t.ao_shader) t.mismatches.push_back("ssao");
}

// The blur shader run once more for this pixel, recording the taps it read.
void trace_blur(const FrameResult& f, const RenderSettings& s, PixelTrace& t) {
    const FrameBuffers& b = f.buffers;
    const shaders::BlurUniforms u = blur_uniforms(s);
    const bool bilateral = u.bilateral;
    t.blur = bilateral ? "bilateral" : "box4";
    t.ao_blurred = b.ssao_blur->at(t.x, t.y);
    if (bilateral && b.position->at(t.x, t.y).w == 0.0f) return;  // a background pixel keeps its AO
    shaders::BlurTrace trace;
    const shaders::Invocation<float> pixel{t.x, t.y, 1, 1};
    const float again = bilateral ? shaders::blur_bilateral4_fragment<float>(pixel, *b.ssao, *b.position, u.sigma, &trace)
                                  : shaders::blur_box4_fragment<float>(pixel, *b.ssao, &trace);
    for (const shaders::BlurTap& tap : trace.taps) t.taps.push_back({tap.x, tap.y, tap.ao, tap.weight});
    if (again != t.ao_blurred) t.mismatches.push_back("blur");
}

// The lighting shader run once more for this pixel, with a trace: each light's terms are the
// ones the shader computed, on the frame's own G-buffer.
void trace_lighting(const FrameResult& f, const Scene& scene, const FrameCamera& cam, const RenderSettings& s, PixelTrace& t) {
    const FrameBuffers& b = f.buffers;
    t.lit_shader = b.lighting->at(t.x, t.y);
    if (!t.covered) return;
    const shaders::LightingImages g = lighting_images(b, s);
    const shaders::LightingUniforms u = lighting_uniforms(scene, cam, s);
    bool covered = false;
    const shaders::SurfaceInputs<float> in = shaders::lighting_inputs<float>(g, {t.x, t.y, 1, 1}, covered);
    shaders::LightingTrace trace;
    t.lit_traced = shaders::lighting_fragment<float>(in, u, &trace);
    t.ambient = trace.ambient;
    t.ao_on_all = u.ao_apply == shaders::AoApply::All;
    t.ao_applied = in.ambient_occlusion;
    t.unoccluded = trace.unoccluded;
    for (std::size_t i = 0; i < trace.lights.size(); ++i) {
        const shaders::LightTerms& k = trace.lights[i];
        LightRecord r;
        r.name = i < scene.lights.size() ? (scene.lights[i].name.empty() ? "light" : scene.lights[i].name) : "headlight (the scene has no lights)";
        r.n = t.normal;
        r.v = trace.v;
        r.l = k.l;
        r.h = k.h;
        r.n_dot_l = k.n_dot_l;
        r.attenuation = k.attenuation;
        r.irradiance = k.irradiance;
        r.diffuse = k.diffuse;
        r.specular = k.specular;
        r.contribution = k.diffuse + k.specular;
        t.lights.push_back(r);
    }
    // The frame may have run the lane instantiation; the trace ran the scalar one. One source:
    // they agree to the bit, or the engine's loads or dispatch are broken.
    if (std::memcmp(&t.lit_traced, &t.lit_shader, sizeof t.lit_traced) != 0) t.mismatches.push_back("lighting");
}

}  // namespace

PixelTrace trace_pixel(const Scene& scene, const RenderSettings& settings, int x, int y) {
    if (x < 0 || y < 0 || x >= settings.width || y >= settings.height)
        throw InputError("--pixel " + std::to_string(x) + "," + std::to_string(y) + ": outside the " + std::to_string(settings.width) +
                         "x" + std::to_string(settings.height) + " image");
    RenderSettings s = settings;
    s.outputs.clear();
    const FrameResult f = render_frame(scene, s);
    const FrameCamera cam = resolve_camera(scene, s);
    const FrameBuffers& b = f.buffers;
    PixelTrace t;
    t.x = x, t.y = y;
    t.scene = scene.source;
    t.camera = cam.name;
    const glm::vec4 p = b.position->at(x, y);
    t.covered = p.w != 0.0f;
    t.position = glm::vec3(p);
    t.normal = b.normal->at(x, y);
    const glm::u8vec4 a = b.albedo->at(x, y);
    const float* srgb = srgb8_to_linear_table();
    t.albedo = glm::vec3(srgb[a.r], srgb[a.g], srgb[a.b]);
    if (b.emissive) t.emissive = b.emissive->at(x, y);
    t.fragments = fragment_history(scene, s, cam, x, y, b.depth->at(x, y));
    t.ssao = s.ssao.enabled;
    if (t.ssao) trace_ssao(f, cam, s, t);
    if (t.ssao && s.blur != BlurMode::None) trace_blur(f, s, t);
    trace_lighting(f, scene, cam, s, t);
    t.final = b.final->at(x, y);
    return t;
}

}  // namespace tessera::debug
