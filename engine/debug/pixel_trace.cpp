#include "debug/pixel_trace.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/color.hpp"
#include "core/error.hpp"
#include "debug/fragment_history.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/composite.hpp"
#include "shaders_cpp/lighting.hpp"
#include "shaders_cpp/ssao.hpp"

namespace tessera::debug {
namespace {

float smoothstep01(float x) {
    const float t = glm::clamp(x, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The SSAO shader's steps for one pixel, recorded (shaders_cpp/ssao.cpp does the same sums).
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
    const glm::vec3 p = t.position * (1.0f - s.ssao.center_offset);
    t.noise = (*b.ssao_noise)[static_cast<std::size_t>((t.y / step % shaders::kNoiseSize) * shaders::kNoiseSize + t.x / step % shaders::kNoiseSize)];
    const glm::mat3 tbn = shaders::ssao_tbn(t.normal, t.noise);
    t.tangent = tbn[0];
    t.bitangent = tbn[1];
    float occlusion = 0.0f;
    for (const glm::vec3& k : *b.ssao_kernel) {
        SsaoSampleRecord r;
        r.kernel = k;
        r.rotated = tbn * k;
        r.view_position = p + r.rotated * s.ssao.radius;
        const glm::vec4 offset = cam.projection * glm::vec4(r.view_position, 1.0f);
        if (!(offset.w > 0.0f)) {
            r.note = "behind the camera";
        } else {
            const float nx = offset.x / offset.w, ny = offset.y / offset.w;
            r.pixel_x = static_cast<int>(std::floor(glm::clamp((nx * 0.5f + 0.5f) * s.width, 0.0f, s.width - 1.0f)));
            r.pixel_y = static_cast<int>(std::floor(glm::clamp((0.5f - ny * 0.5f) * s.height, 0.0f, s.height - 1.0f)));
            const glm::vec4 scene = b.position->at(r.pixel_x, r.pixel_y);
            if (scene.w == 0.0f) {
                r.note = "lands on background";
            } else {
                r.scene_depth = scene.z;
                r.range = smoothstep01(s.ssao.radius / std::fmax(std::fabs(p.z - scene.z), 1e-30f));
                r.occluded = scene.z >= r.view_position.z + s.ssao.bias;
                if (r.occluded) occlusion += r.range;
            }
        }
        t.samples.push_back(r);
    }
    t.ao_traced = 1.0f - occlusion / static_cast<float>(b.ssao_kernel->size());
    if (std::fabs(t.ao_traced - t.ao_shader) > 1e-5f) t.mismatches.push_back("ssao");
}

void trace_blur(const FrameResult& f, const RenderSettings& s, PixelTrace& t) {
    const FrameBuffers& b = f.buffers;
    t.blur = s.blur == BlurMode::Bilateral ? "bilateral" : "box4";
    t.ao_blurred = b.ssao_blur->at(t.x, t.y);
    const glm::vec4 centre = b.position->at(t.x, t.y);
    if (s.blur == BlurMode::Bilateral && centre.w == 0.0f) return;
    for (int dy = -2; dy < 2; ++dy)
        for (int dx = -2; dx < 2; ++dx) {
            const int x = std::clamp(t.x + dx, 0, s.width - 1), y = std::clamp(t.y + dy, 0, s.height - 1);
            float w = 1.0f;
            if (s.blur == BlurMode::Bilateral) {
                const glm::vec4 p = b.position->at(x, y);
                const float d = (p.z - centre.z) / (0.5f * s.ssao.radius);
                w = p.w == 0.0f ? 0.0f : std::exp(-0.5f * d * d);
            }
            t.taps.push_back({x, y, b.ssao->at(x, y), w});
        }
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
