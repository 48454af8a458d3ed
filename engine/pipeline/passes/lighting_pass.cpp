// Deferred lighting: every covered pixel of the G-buffer, every light, plus ambient x AO.
// It has a vectorised copy (engine/simd/lighting_wide.hpp), bit for bit the shader and
// checked against it every frame (vector_path.hpp).
#include "core/color.hpp"
#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/lighting.hpp"
#include "simd/lighting_wide_inputs.hpp"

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
        b.lighting.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        shaders::LightingUniforms u;
        for (const Light& l : frame.scene.lights) u.lights.push_back(to_view_light(l, frame.camera.view));
        if (u.lights.empty()) u.lights.push_back(headlight());
        u.ambient = glm::vec3(frame.settings.ambient);
        const char* ao_name = ao_input(frame.settings);
        const ImageR32F* ao = ao_name == nullptr ? nullptr : (std::string(ao_name) == "ssao" ? &*b.ssao : &*b.ssao_blur);
        const float* srgb = srgb8_to_linear_table();
        // The shader's inputs at covered pixel (x, y).
        auto inputs_at = [&](int x, int y, const glm::vec4& p) {
            const glm::u8vec4 a = b.albedo->at(x, y);
            return shaders::LightingInputs{glm::vec3(p), b.normal->at(x, y), glm::vec3(srgb[a.r], srgb[a.g], srgb[a.b]),
                                           b.emissive ? b.emissive->at(x, y) : glm::vec3(0.0f), ao ? ao->at(x, y) : 1.0f};
        };
        auto shade = [&](int x, int y) {  // for the vectorised path's check
            const glm::vec4 p = b.position->at(x, y);
            return p.w == 0.0f ? glm::vec3(0.0f) : shaders::lighting_fragment(inputs_at(x, y, p), u);
        };
        if (const auto isa = lighting_isa(frame.settings); isa && run_vectorised(frame, *isa, u, ao, shade)) return;
        frame.report.shader_paths.emplace_back("lighting", "scalar");
        const BreakAt stop = break_at(frame.settings, "lighting");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            const glm::vec4 p = b.position->at(x, y);
            if (p.w == 0.0f) {  // background stays black
                b.lighting->at(x, y) = glm::vec3(0.0f);
                return;
            }
            const shaders::LightingInputs in = inputs_at(x, y, p);
            // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
            b.lighting->at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::lighting_fragment(in, u));
        });
    }

private:
    static std::optional<simd::Isa> lighting_isa(const RenderSettings& s) {
        if (static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height) * 4 >= (1ull << 31)) return {};
        return vector_isa(s, "lighting");
    }

    // False, with a warning, if the vectorised lighting disagrees with the shader.
    template <class Shade>
    static bool run_vectorised(FrameContext& frame, simd::Isa isa, const shaders::LightingUniforms& u, const ImageR32F* ao,
                               const Shade& shade) {
        FrameBuffers& b = frame.buffers;
        std::vector<simd::LightWide> lights;
        const simd::LightingImages images{*b.position, *b.normal, *b.albedo, b.emissive ? &*b.emissive : nullptr, ao, *b.lighting};
        const simd::LightingWideFrame f = simd::lighting_wide_frame(images, u, lights);
        constexpr int kBand = 8;
        frame.pool.parallel_for(static_cast<std::size_t>((f.height + kBand - 1) / kBand), [&](std::size_t band) {
            const int y0 = static_cast<int>(band) * kBand;
            simd::lighting_wide_rows(isa, f, y0, std::min(f.height, y0 + kBand));
        });
        if (const std::int64_t i = first_mismatch(*b.lighting, kVectorPathChecks, shade); i >= 0) {
            warn("lighting: the vectorised lighting (engine/simd/) differs from shaders_cpp/lighting.cpp at pixel (" +
                 std::to_string(i % f.width) + ", " + std::to_string(i / f.width) +
                 ") (was the shader edited?); this frame uses the scalar shader (--scalar-shaders skips the check)");
            return false;
        }
        frame.report.shader_paths.emplace_back("lighting", simd::isa_name(isa));
        return true;
    }
};

}  // namespace

std::unique_ptr<Pass> make_lighting_pass() { return std::make_unique<LightingPass>(); }

}  // namespace tessera
