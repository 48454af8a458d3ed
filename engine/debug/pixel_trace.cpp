#include "debug/pixel_trace.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/color.hpp"
#include "core/error.hpp"
#include "debug/fragment_history.hpp"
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
    t.ssao_method = s.ssao.method == AoMethod::Gtao ? "gtao" : "kernel";
    t.ao_shader = b.ssao->at(t.x, t.y);
    t.ao_traced = t.ao_shader;
    if (!t.covered || s.ssao.method != AoMethod::Kernel) return;
    const int step = s.ssao.half_resolution ? 2 : 1;
    if (step == 2 && (t.x % 2 || t.y % 2)) {
        t.ssao_method += " (half resolution: this pixel's AO is upsampled from its neighbours; trace an even pixel)";
        return;
    }
    shaders::SsaoUniforms u;
    u.kernel = &*b.ssao_kernel;
    u.noise = &*b.ssao_noise;
    u.projection = cam.projection;
    u.radius = s.ssao.radius;
    u.bias = s.ssao.bias;
    u.center_offset = s.ssao.center_offset;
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
    const bool bilateral = s.blur == BlurMode::Bilateral;
    t.blur = bilateral ? "bilateral" : "box4";
    t.ao_blurred = b.ssao_blur->at(t.x, t.y);
    if (bilateral && b.position->at(t.x, t.y).w == 0.0f) return;  // a background pixel keeps its AO
    shaders::BlurTrace trace;
    const shaders::Invocation<float> pixel{t.x, t.y, 1, 1};
    const float again = bilateral ? shaders::blur_bilateral4_fragment<float>(pixel, *b.ssao, *b.position, 0.5f * s.ssao.radius, &trace)
                                  : shaders::blur_box4_fragment<float>(pixel, *b.ssao, &trace);
    for (const shaders::BlurTap& tap : trace.taps) t.taps.push_back({tap.x, tap.y, tap.ao, tap.weight});
    if (again != t.ao_blurred) t.mismatches.push_back("blur");
}

void trace_lighting(const FrameResult& f, const Scene& scene, const FrameCamera& cam, const RenderSettings& s, PixelTrace& t) {
    t.lit_shader = f.buffers.lighting->at(t.x, t.y);
    if (!t.covered) return;
    const float ao = !s.ssao.enabled ? 1.0f : (s.blur == BlurMode::None ? t.ao_shader : t.ao_blurred);
    t.ambient = glm::vec3(s.ambient) * t.albedo * ao;
    glm::vec3 sum = t.ambient + t.emissive;
    const glm::vec3 v = glm::normalize(-t.position);
    std::vector<std::pair<std::string, shaders::ViewLight>> lights;
    for (const Light& l : scene.lights) lights.emplace_back(l.name, to_view_light(l, cam.view));
    if (lights.empty()) lights.emplace_back("headlight (the scene has no lights)", headlight());
    for (const auto& [name, light] : lights) {
        // Each light's share, from the shader itself: one light, no ambient, no emission.
        shaders::LightingUniforms one;
        one.lights = {light};
        one.ambient = glm::vec3(0.0f);
        const shaders::LightingInputs in{t.position, t.normal, t.albedo, glm::vec3(0.0f), 1.0f};
        LightRecord r;
        r.name = name.empty() ? "light" : name;
        r.n = t.normal;
        r.v = v;
        if (light.type == shaders::ViewLight::Type::Directional) {
            r.l = -light.direction;
            r.attenuation = 1.0f;
        } else {
            const glm::vec3 d = light.position - t.position;
            const float dist = std::max(glm::length(d), 1e-3f);
            r.l = d / dist;
            r.attenuation = 1.0f / (dist * dist);
        }
        r.h = glm::normalize(r.l + v);
        r.n_dot_l = glm::dot(r.n, r.l);
        r.irradiance = light.intensity * r.attenuation;
        r.contribution = shaders::lighting_fragment(in, one);
        one.specular = 0.0f;
        r.diffuse = shaders::lighting_fragment(in, one);
        r.specular = r.contribution - r.diffuse;
        sum += r.contribution;
        t.lights.push_back(r);
    }
    t.lit_traced = sum;
    if (glm::length(t.lit_traced - t.lit_shader) > 1e-4f * (1.0f + glm::length(t.lit_shader))) t.mismatches.push_back("lighting");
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
