// The CPU side of SSAO, once per frame: the sample kernel and the 4x4 noise texture.
#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera {
namespace {

class SsaoKernelPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"ssao_kernel", {}, {{"ssao_noise", "rgb32f"}}, {}};
        if (frame.settings.ssao.method == AoMethod::Kernel) d.outputs.push_back({"ssao_kernel", "rgb32f"});
        return d;
    }
    std::string skip_reason(const FrameContext& frame) const override {
        return frame.settings.ssao.enabled ? std::string() : "--no-ssao";
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        const SsaoSettings& s = frame.settings.ssao;
        // GTAO walks the depth buffer instead of using a kernel; it still takes the noise.
        if (s.method == AoMethod::Kernel) frame.buffers.ssao_kernel = shaders::make_ssao_kernel(s.samples, s.kernel, s.seed);
        frame.buffers.ssao_noise = s.noise ? shaders::make_ssao_noise(s.samples, s.seed) : shaders::make_constant_noise();
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_kernel_pass() { return std::make_unique<SsaoKernelPass>(); }

}  // namespace tessera
