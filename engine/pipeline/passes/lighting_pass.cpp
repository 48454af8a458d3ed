// Deferred lighting: every covered pixel of the G-buffer, every light, plus ambient x AO.
#include "core/color.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/lighting.hpp"

namespace tessera {
namespace {

// The AO buffer lighting reads: blurred if there is a blur, raw otherwise, none without SSAO.
const char* ao_input(const RenderSettings& s) {
    if (!s.ssao.enabled) return nullptr;
    return s.blur == BlurMode::None ? "ssao" : "ssao_blur";
}

class LightingPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"lighting", {"position", "normal", "albedo"}, {{"lighting", "rgb32f"}}, {}};
        if (const char* ao = ao_input(frame.settings)) d.inputs.emplace_back(ao);
        if (frame.scene.uses_emission()) d.inputs.emplace_back("emissive");
        return d;
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        FrameBuffers& b = frame.buffers;
        const int w = frame.settings.width, h = frame.settings.height;
        b.lighting.emplace(w, h, glm::vec3(0.0f));
        shaders::LightingUniforms u;
        for (const Light& l : frame.scene.lights) u.lights.push_back(to_view_light(l, frame.camera.view));
        if (u.lights.empty()) u.lights.push_back(headlight());
        u.ambient = glm::vec3(frame.settings.ambient);
        const char* ao_name = ao_input(frame.settings);
        const ImageR32F* ao = ao_name == nullptr ? nullptr : (std::string(ao_name) == "ssao" ? &*b.ssao : &*b.ssao_blur);
        const float* srgb = srgb8_to_linear_table();
        const BreakAt stop = break_at(frame.settings, "lighting");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            const glm::vec4 p = b.position->at(x, y);
            if (p.w == 0.0f) return;  // background stays black
            const glm::u8vec4 a = b.albedo->at(x, y);
            const shaders::LightingInputs in{glm::vec3(p), b.normal->at(x, y),
                                             glm::vec3(srgb[a.r], srgb[a.g], srgb[a.b]),
                                             b.emissive ? b.emissive->at(x, y) : glm::vec3(0.0f),
                                             ao ? ao->at(x, y) : 1.0f};
            b.lighting->at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::lighting_fragment(in, u));
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_lighting_pass() { return std::make_unique<LightingPass>(); }

}  // namespace tessera
