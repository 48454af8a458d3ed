// The composite: tone map and encode the linear lighting result for display. It has a
// vectorised copy (engine/simd/composite_wide.hpp), bit for bit the shader and checked
// against it every frame (vector_path.hpp).
#include "core/color.hpp"
#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/composite.hpp"
#include "simd/composite_wide.hpp"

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
        if (const auto isa = composite_isa(frame.settings); isa && run_vectorised(frame, *isa, u, hdr, out)) return;
        frame.report.shader_paths.emplace_back("composite", "scalar");
        const BreakAt stop = break_at(frame.settings, "composite");
        for_each_pixel(frame.pool, w, h, [&](int x, int y) {
            const glm::vec3& radiance = hdr.at(x, y);
            out.at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::composite_fragment(radiance, u));
        });
    }

private:
    static std::optional<simd::Isa> composite_isa(const RenderSettings& s) {
        if (static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height) * 3 >= (1ull << 31)) return {};
        return vector_isa(s, "composite");
    }

    // False, with a warning, if the vectorised composite disagrees with the shader.
    static bool run_vectorised(FrameContext& frame, simd::Isa isa, const shaders::CompositeUniforms& u, const ImageRGB32F& hdr,
                               ImageRGBA8& out) {
        const Srgb8Tables t = srgb8_tables();
        simd::CompositeWideFrame f;
        f.hdr = &hdr.data()->x;
        f.width = hdr.width();
        f.height = hdr.height();
        f.exposure = u.exposure;
        f.srgb_threshold = t.threshold;
        f.srgb_bucket_code = t.bucket_code;
        f.srgb_first_bucket = t.first_bucket;
        f.srgb_shift = t.shift;
        f.out = &out.data()->x;
        constexpr int kBand = 8;
        frame.pool.parallel_for(static_cast<std::size_t>((f.height + kBand - 1) / kBand), [&](std::size_t band) {
            const int y0 = static_cast<int>(band) * kBand;
            simd::composite_wide_rows(isa, f, y0, std::min(f.height, y0 + kBand));
        });
        const auto scalar_at = [&](int x, int y) { return shaders::composite_fragment(hdr.at(x, y), u); };
        if (const std::int64_t i = first_mismatch(out, kVectorPathChecks, scalar_at); i >= 0) {
            warn("composite: the vectorised composite (engine/simd/) differs from shaders_cpp/composite.cpp at pixel (" +
                 std::to_string(i % f.width) + ", " + std::to_string(i / f.width) +
                 ") (was the shader edited?); this frame uses the scalar shader (--scalar-shaders skips the check)");
            return false;
        }
        frame.report.shader_paths.emplace_back("composite", simd::isa_name(isa));
        return true;
    }
};

}  // namespace

std::unique_ptr<Pass> make_composite_pass() { return std::make_unique<CompositePass>(); }

}  // namespace tessera
