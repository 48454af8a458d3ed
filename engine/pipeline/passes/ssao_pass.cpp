// Screen-space ambient occlusion: the SSAO (or GTAO) shader for every pixel of the G-buffer,
// or, at half resolution, for every other pixel and then upsampled by depth.
#include <cmath>

#include "pipeline/passes/passes.hpp"
#include "shaders_cpp/gtao.hpp"
#include "shaders_cpp/ssao.hpp"

namespace tessera {
namespace {

// Of the (up to) four half-resolution samples around full-resolution pixel (x, y), the one
// whose surface depth is closest to the pixel's own: "nearest-depth upsampling", which keeps
// AO from bleeding across silhouettes as bilinear upsampling would.
float upsample_nearest_depth(int x, int y, const ImageR32F& low, const ImageRGBA32F& position) {
    const glm::vec4 p = position.at(x, y);
    if (p.w == 0.0f) return 1.0f;
    const int i0 = x / 2, j0 = y / 2;
    const int i1 = x % 2 == 1 ? std::min(i0 + 1, low.width() - 1) : std::max(i0 - 1, 0);
    const int j1 = y % 2 == 1 ? std::min(j0 + 1, low.height() - 1) : std::max(j0 - 1, 0);
    float best = low.at(i0, j0), best_dz = INFINITY;
    for (int j : {j0, j1})
        for (int i : {i0, i1}) {
            const glm::vec4 s = position.at(std::min(2 * i, position.width() - 1), std::min(2 * j, position.height() - 1));
            if (s.w == 0.0f) continue;
            const float dz = std::fabs(s.z - p.z);
            if (dz < best_dz) best_dz = dz, best = low.at(i, j);
        }
    return best;
}

class SsaoPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"ssao", {"position", "normal", "ssao_noise"}, {{"ssao", "r32f"}}, {}};
        if (frame.settings.ssao.method == AoMethod::Kernel) d.inputs.emplace_back("ssao_kernel");
        return d;
    }
    std::string skip_reason(const FrameContext& frame) const override {
        return frame.settings.ssao.enabled ? std::string() : "--no-ssao";
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        FrameBuffers& b = frame.buffers;
        const SsaoSettings& s = frame.settings.ssao;
        const int w = frame.settings.width, h = frame.settings.height;
        const int step = s.half_resolution ? 2 : 1;
        shaders::SsaoUniforms u;
        u.kernel = b.ssao_kernel ? &*b.ssao_kernel : nullptr;
        u.noise = &*b.ssao_noise;
        u.projection = frame.camera.projection;
        u.radius = s.radius;
        u.bias = s.bias;
        u.center_offset = s.center_offset;
        u.pixel_step = step;
        shaders::GtaoUniforms g;
        g.noise = u.noise;
        g.projection = u.projection;
        g.radius = s.radius;
        g.pixel_step = step;
        shaders::gtao_budget(s.samples, g.slices, g.steps);
        const shaders::SsaoInputs in{*b.position, *b.normal};
        const BreakAt stop = break_at(frame.settings, "ssao");
        const bool gtao = s.method == AoMethod::Gtao;
        auto shade = [&](int x, int y) {
            return (TESSERA_BREAK(stop, x, y), gtao ? shaders::gtao_fragment(x, y, in, g) : shaders::ssao_fragment(x, y, in, u));
        };
        b.ssao.emplace(w, h, 1.0f);
        ImageR32F& ao = *b.ssao;
        if (step == 1) {
            for_each_pixel(frame.pool, w, h, [&](int x, int y) { ao.at(x, y) = shade(x, y); });
            return;
        }
        ImageR32F low((w + 1) / 2, (h + 1) / 2, 1.0f);
        for_each_pixel(frame.pool, low.width(), low.height(), [&](int i, int j) { low.at(i, j) = shade(2 * i, 2 * j); });
        for_each_pixel(frame.pool, w, h, [&](int x, int y) { ao.at(x, y) = upsample_nearest_depth(x, y, low, *b.position); });
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_pass() { return std::make_unique<SsaoPass>(); }

}  // namespace tessera
