// Screen-space ambient occlusion: the SSAO shader for every pixel of the G-buffer.
#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/ssao.hpp"

namespace tessera {
namespace {

class SsaoPass final : public Pass {
public:
    PassDesc describe(const FrameContext&) const override {
        return {"ssao", {"position", "normal", "ssao_kernel", "ssao_noise"}, {{"ssao", "r32f"}}, {}};
    }
    std::string skip_reason(const FrameContext& frame) const override {
        return frame.settings.ssao.enabled ? std::string() : "--no-ssao";
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        FrameBuffers& b = frame.buffers;
        const int w = frame.settings.width, h = frame.settings.height;
        b.ssao.emplace(w, h, 1.0f);
        shaders::SsaoUniforms u;
        u.kernel = &*b.ssao_kernel;
        u.noise = &*b.ssao_noise;
        u.projection = frame.camera.projection;
        u.radius = frame.settings.ssao.radius;
        u.bias = frame.settings.ssao.bias;
        u.center_offset = frame.settings.ssao.center_offset;
        const shaders::SsaoInputs in{*b.position, *b.normal};
        ImageR32F& ao = *b.ssao;
        const BreakAt stop = break_at(frame.settings, "ssao");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            ao.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::ssao_fragment(x, y, in, u));
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_pass() { return std::make_unique<SsaoPass>(); }

}  // namespace tessera
