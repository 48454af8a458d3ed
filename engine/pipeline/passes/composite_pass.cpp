// The composite: tone map and encode the linear lighting result for display.
#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/composite.hpp"

namespace tessera {
namespace {

class CompositePass final : public Pass {
public:
    PassDesc describe(const FrameContext&) const override {
        return {"composite", {"lighting"}, {{"final", "rgba8_srgb"}}, {}};
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        const int w = frame.settings.width, h = frame.settings.height;
        frame.buffers.final.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        const shaders::CompositeUniforms u{frame.settings.exposure};
        const ImageRGB32F& hdr = *frame.buffers.lighting;
        ImageRGBA8& out = *frame.buffers.final;
        const BreakAt stop = break_at(frame.settings, "composite");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            const glm::vec3& radiance = hdr.at(x, y);
            out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::composite_fragment(radiance, u));
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_composite_pass() { return std::make_unique<CompositePass>(); }

}  // namespace tessera
