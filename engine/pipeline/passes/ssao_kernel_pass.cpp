// The CPU side of SSAO, once per frame: the sample kernel and the 4x4 noise texture.
#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera {
namespace {

class SsaoKernelPass final : public Pass {
public:
    PassDesc describe(const FrameContext&) const override {
        return {"ssao_kernel", {}, {{"ssao_kernel", "rgb32f"}, {"ssao_noise", "rgb32f"}}, {}};
    }
    std::string skip_reason(const FrameContext& frame) const override {
        return frame.settings.ssao.enabled ? std::string() : "--no-ssao";
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        const SsaoSettings& s = frame.settings.ssao;
        frame.buffers.ssao_kernel = shaders::make_ssao_kernel(s.samples, s.kernel, s.seed);
        frame.buffers.ssao_noise = shaders::make_ssao_noise(s.samples, s.seed);
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_kernel_pass() { return std::make_unique<SsaoKernelPass>(); }

}  // namespace tessera
