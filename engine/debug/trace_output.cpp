// `tessera trace`'s two forms: text to read, JSON for tools.
#include <cstdarg>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "debug/pixel_trace.hpp"

namespace tessera::debug {
namespace {

std::string v3(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", v.x, v.y, v.z);
    return buf;
}
nlohmann::ordered_json j3(const glm::vec3& v) { return {v.x, v.y, v.z}; }

void line(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void line(std::string& out, const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    out += buf;
    out += '\n';
}

}  // namespace

std::string trace_text(const PixelTrace& t) {
    std::string o;
    line(o, "pixel (%d, %d) of %s, camera '%s'", t.x, t.y, t.scene.c_str(), t.camera.c_str());
    line(o, "\n1. G-buffer: %zu fragment(s) fell on this pixel", t.fragments.size());
    for (const FragmentRecord& f : t.fragments)
        line(o, "   %-8s %s, triangle %u (instance %u)%s: barycentrics %s, depth %.9g, %s face -- %s", f.outcome.c_str(), f.mesh.c_str(),
             f.triangle, f.instance, f.clipped ? " [clipped]" : "", v3(f.barycentrics).c_str(), f.depth, f.front_facing ? "front" : "back",
             f.detail.c_str());
    if (!t.covered) line(o, "   background: nothing covers this pixel");
    else
        line(o, "   wrote: position %s, normal %s, albedo (linear) %s, emission %s", v3(t.position).c_str(), v3(t.normal).c_str(),
             v3(t.albedo).c_str(), v3(t.emissive).c_str());
    if (t.ssao) {
        line(o, "\n2. SSAO (%s)", t.ssao_method.c_str());
        if (!t.samples.empty()) {
            line(o, "   noise %s -> TBN by Gram-Schmidt: tangent %s, bitangent %s, normal %s", v3(t.noise).c_str(), v3(t.tangent).c_str(),
                 v3(t.bitangent).c_str(), v3(t.normal).c_str());
            for (std::size_t i = 0; i < t.samples.size(); ++i) {
                const SsaoSampleRecord& s = t.samples[i];
                if (!s.note.empty()) {
                    line(o, "   sample %2zu: kernel %s -> view %s: %s, occludes nothing", i, v3(s.kernel).c_str(), v3(s.view_position).c_str(),
                         s.note.c_str());
                    continue;
                }
                line(o, "   sample %2zu: kernel %s, rotated %s, view %s -> pixel (%d, %d), depth there %.5g, range %.3f: %s", i,
                     v3(s.kernel).c_str(), v3(s.rotated).c_str(), v3(s.view_position).c_str(), s.pixel_x, s.pixel_y, s.scene_depth, s.range,
                     s.occluded ? "OCCLUDED" : "open");
            }
        }
        line(o, "   AO = %.6f%s", t.ao_shader, t.samples.empty() ? "" : (" (1 - occlusion / N; the trace's sum gives " + std::to_string(t.ao_traced) + ")").c_str());
        if (!t.blur.empty()) {
            line(o, "\n3. Blur (%s): %zu taps", t.blur.c_str(), t.taps.size());
            for (const BlurTapRecord& b : t.taps) line(o, "   (%d, %d) AO %.4f weight %.4f", b.x, b.y, b.ao, b.weight);
            line(o, "   blurred AO = %.6f", t.ao_blurred);
        }
    }
    if (t.ao_on_all)
        line(o, "\n4. Lighting (--ao-apply all: the AO darkens the whole result): ambient x albedo = %s", v3(t.ambient).c_str());
    else
        line(o, "\n4. Lighting: ambient x albedo x AO = %s", v3(t.ambient).c_str());
    for (const LightRecord& l : t.lights)
        line(o, "   %s: N %s, L %s, V %s, H %s, N.L %.4f, 1/d^2 %.4g, irradiance %s -> diffuse %s + specular %s", l.name.c_str(),
             v3(l.n).c_str(), v3(l.l).c_str(), v3(l.v).c_str(), v3(l.h).c_str(), l.n_dot_l, l.attenuation, v3(l.irradiance).c_str(),
             v3(l.diffuse).c_str(), v3(l.specular).c_str());
    if (t.ao_on_all)
        line(o, "   + emission %s = %s, x AO %.6f = %s (linear radiance)", v3(t.emissive).c_str(), v3(t.unoccluded).c_str(), t.ao_applied,
             v3(t.lit_shader).c_str());
    else
        line(o, "   + emission %s = %s (linear radiance)", v3(t.emissive).c_str(), v3(t.lit_shader).c_str());
    line(o, "\n5. Composite: exposure, ACES tone map, sRGB -> final (%d, %d, %d)", t.final.r, t.final.g, t.final.b);
    for (const std::string& m : t.mismatches)
        line(o, "\nWARNING: the %s shader wrote a value the lecture's steps above do not give -- a bug in it?", m.c_str());
    return o;
}

std::string trace_json(const PixelTrace& t) {
    nlohmann::ordered_json j;
    j["pixel"] = {t.x, t.y};
    j["scene"] = t.scene;
    j["camera"] = t.camera;
    auto& frags = j["gbuffer"]["fragments"] = nlohmann::ordered_json::array();
    for (const FragmentRecord& f : t.fragments)
        frags.push_back({{"mesh", f.mesh}, {"instance", f.instance}, {"triangle", f.triangle}, {"barycentrics", j3(f.barycentrics)},
                         {"depth", f.depth}, {"front_facing", f.front_facing}, {"clipped", f.clipped}, {"outcome", f.outcome},
                         {"detail", f.detail}});
    j["gbuffer"]["covered"] = t.covered;
    j["gbuffer"]["position"] = j3(t.position);
    j["gbuffer"]["normal"] = j3(t.normal);
    j["gbuffer"]["albedo"] = j3(t.albedo);
    j["gbuffer"]["emissive"] = j3(t.emissive);
    if (t.ssao) {
        auto& s = j["ssao"];
        s["method"] = t.ssao_method;
        s["noise"] = j3(t.noise);
        s["tangent"] = j3(t.tangent);
        s["bitangent"] = j3(t.bitangent);
        s["samples"] = nlohmann::ordered_json::array();
        for (const SsaoSampleRecord& r : t.samples)
            s["samples"].push_back({{"kernel", j3(r.kernel)}, {"rotated", j3(r.rotated)}, {"view_position", j3(r.view_position)},
                                    {"pixel", {r.pixel_x, r.pixel_y}}, {"scene_depth", r.scene_depth}, {"range", r.range},
                                    {"occluded", r.occluded}, {"note", r.note}});
        s["ao"] = t.ao_shader;
        s["ao_traced"] = t.ao_traced;
        if (!t.blur.empty()) {
            j["blur"]["mode"] = t.blur;
            j["blur"]["taps"] = nlohmann::ordered_json::array();
            for (const BlurTapRecord& b : t.taps) j["blur"]["taps"].push_back({{"pixel", {b.x, b.y}}, {"ao", b.ao}, {"weight", b.weight}});
            j["blur"]["ao"] = t.ao_blurred;
        }
    }
    j["lighting"]["ambient"] = j3(t.ambient);
    j["lighting"]["lights"] = nlohmann::ordered_json::array();
    for (const LightRecord& l : t.lights)
        j["lighting"]["lights"].push_back({{"name", l.name}, {"N", j3(l.n)}, {"L", j3(l.l)}, {"V", j3(l.v)}, {"H", j3(l.h)},
                                           {"n_dot_l", l.n_dot_l}, {"attenuation", l.attenuation}, {"irradiance", j3(l.irradiance)},
                                           {"diffuse", j3(l.diffuse)}, {"specular", j3(l.specular)}});
    j["lighting"]["emissive"] = j3(t.emissive);
    j["lighting"]["ao_apply"] = t.ao_on_all ? "all" : "ambient";
    if (t.ao_on_all) j["lighting"]["unoccluded"] = j3(t.unoccluded), j["lighting"]["ao"] = t.ao_applied;
    j["lighting"]["result"] = j3(t.lit_shader);
    j["final"] = {t.final.r, t.final.g, t.final.b};
    j["mismatches"] = t.mismatches;
    return j.dump(2) + "\n";
}

}  // namespace tessera::debug
