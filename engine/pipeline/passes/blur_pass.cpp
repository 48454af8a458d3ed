// Blurs the raw AO to remove the noise texture's 4x4 pattern: shaders_cpp/blur.cpp, one pixel at
// a time (--threads 0, --break-pixel, --scalar-shaders) or on the CPU's widest lanes, the same
// source either way.
#include "core/error.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/blur.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

class BlurPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"blur", {"ssao"}, {{"ssao_blur", "r32f"}}, {}};
        if (frame.settings.blur == BlurMode::Bilateral) d.inputs.emplace_back("position");
        return d;
    }
    std::string skip_reason(const FrameContext& frame) const override {
        if (!frame.settings.ssao.enabled) return "--no-ssao";
        return frame.settings.blur == BlurMode::None ? "--blur none" : std::string();
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        const int w = frame.settings.width, h = frame.settings.height;
        frame.buffers.ssao_blur.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        ImageR32F& out = *frame.buffers.ssao_blur;
        const shaders::BlurUniforms u = blur_uniforms(frame.settings);
        const bool bilateral = u.bilateral;
        const shaders::BlurInputs in{*frame.buffers.ssao, bilateral ? &*frame.buffers.position : nullptr};
        const std::optional<simd::Isa> isa = vector_isa(frame.settings, "blur");
        frame.report.shader_paths.emplace_back("blur", simd::path_name(isa));
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "blur");
            // One line each: at --break-pixel, `finish` returns there and `step` enters the shader.
            if (bilateral) {
                for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                    const shaders::Invocation<float> pixel{x, y, 1, 1};
                    out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_bilateral4_fragment<float>(pixel, in.ao, *in.position, u.sigma, nullptr));
                });
            } else {
                for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                    const shaders::Invocation<float> pixel{x, y, 1, 1};
                    out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_box4_fragment<float>(pixel, in.ao, nullptr));
                });
            }
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_band(frame.pool, w, h, [&](const shaders::Block& band) {
                shaders::blur_block<Float>(band, in, u, out);
                frame.check.scan(frame.buffers, CheckedBuffer::SsaoBlur, band);  // while the band is in cache
            });
        });
        frame.check.mark_scanned(CheckedBuffer::SsaoBlur);
    }
};

}  // namespace

std::unique_ptr<Pass> make_blur_pass() { return std::make_unique<BlurPass>(); }

}  // namespace tessera
