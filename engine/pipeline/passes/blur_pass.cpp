// Blurs the raw AO to remove the noise texture's 4x4 pattern. The box blur has a vectorised
// copy for the interior (engine/simd/blur_wide.hpp), checked against the shader every frame
// (vector_path.hpp); the border, where taps are clamped, always runs the shader.
#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/blur.hpp"
#include "simd/blur_wide.hpp"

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
        const ImageR32F& ao = *frame.buffers.ssao;
        ImageR32F& out = *frame.buffers.ssao_blur;
        const BreakAt stop = break_at(frame.settings, "blur");
        if (frame.settings.blur == BlurMode::Bilateral) {
            const ImageRGBA32F& position = *frame.buffers.position;
            const float sigma = 0.5f * frame.settings.ssao.radius;
            frame.report.shader_paths.emplace_back("blur", "scalar");
            for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_bilateral4(x, y, ao, position, sigma));
            });
            return;
        }
        if (const auto isa = vector_isa(frame.settings, "blur"); isa && run_vectorised(frame, *isa, ao, out)) return;
        frame.report.shader_paths.emplace_back("blur", "scalar");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::blur_box4(x, y, ao));
        });
    }

private:
    // False, with a warning, if the vectorised blur disagrees with the shader.
    static bool run_vectorised(FrameContext& frame, simd::Isa isa, const ImageR32F& ao, ImageR32F& out) {
        const int w = ao.width(), h = ao.height();
        constexpr int kBand = 8;
        frame.pool.parallel_for(static_cast<std::size_t>((h + kBand - 1) / kBand), [&](std::size_t band) {
            const int y0 = static_cast<int>(band) * kBand, y1 = std::min(h, y0 + kBand);
            for (int y = y0; y < y1; ++y) {
                const bool interior = y >= 2 && y < h - 1;
                for (int x = 0; x < w; ++x) {
                    if (interior && x == 2) x = std::max(2, w - 1);  // the vectorised rows cover [2, w - 1)
                    if (x < w) out.at(x, y) = shaders::blur_box4(x, y, ao);
                }
            }
            simd::box_blur4_interior_rows(isa, ao.data(), w, h, out.data(), std::max(y0, 2), std::min(y1, h - 1));
        });
        const auto scalar_at = [&](int x, int y) { return shaders::blur_box4(x, y, ao); };
        if (const std::int64_t i = first_mismatch(out, kVectorPathChecks, scalar_at); i >= 0) {
            warn("blur: the vectorised box blur (engine/simd/) differs from shaders_cpp/blur.cpp at pixel (" +
                 std::to_string(i % w) + ", " + std::to_string(i / w) +
                 ") (was the shader edited?); this frame uses the scalar shader (--scalar-shaders skips the check)");
            return false;
        }
        frame.report.shader_paths.emplace_back("blur", simd::isa_name(isa));
        return true;
    }
};

}  // namespace

std::unique_ptr<Pass> make_blur_pass() { return std::make_unique<BlurPass>(); }

}  // namespace tessera
