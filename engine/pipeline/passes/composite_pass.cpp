// The composite: tone map and encode the linear lighting result for display:
// shaders_cpp/composite.cpp, one pixel at a time (--threads 0, --break-pixel, --scalar-shaders)
// or on the CPU's widest lanes, the same source either way.
#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/composite.hpp"
#include "simd/dispatch.hpp"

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
        const std::optional<simd::Isa> isa = vector_isa(frame.settings, "composite");
        frame.report.shader_paths.emplace_back("composite", simd::path_name(isa));
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "composite");
            for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                const shaders::vec3<float> radiance(hdr.at(x, y));
                // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
                const shaders::vec4<std::int32_t> c = (TESSERA_BREAK(stop, x, y), shaders::composite_fragment<float>(radiance, u));
                out.at(x, y) = glm::u8vec4(c.x, c.y, c.z, c.w);
            });
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_band(frame.pool, w, h, [&](const shaders::Block& band) { shaders::composite_block<Float>(band, hdr, u, out); });
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_composite_pass() { return std::make_unique<CompositePass>(); }

}  // namespace tessera
