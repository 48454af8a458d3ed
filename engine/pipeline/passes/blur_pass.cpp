// Blurs the raw AO to remove the noise texture's 4x4 pattern.
#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/blur.hpp"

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
        frame.buffers.ssao_blur.emplace(w, h, 1.0f);
        const ImageR32F& ao = *frame.buffers.ssao;
        ImageR32F& out = *frame.buffers.ssao_blur;
        const BreakAt stop = break_at(frame.settings, "blur");
        if (frame.settings.blur == BlurMode::Bilateral) {
            const ImageRGBA32F& position = *frame.buffers.position;
            const float sigma = 0.5f * frame.settings.ssao.radius;
            for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_bilateral4(x, y, ao, position, sigma));
            });
            return;
        }
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_box4(x, y, ao));
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_blur_pass() { return std::make_unique<BlurPass>(); }

}  // namespace tessera
