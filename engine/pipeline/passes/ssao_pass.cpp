// Screen-space ambient occlusion: the SSAO (or GTAO) shader for every pixel of the G-buffer,
// or, at half resolution, for every other pixel and then upsampled by depth.
//
// The kernel SSAO has two implementations: the scalar shader (shaders_cpp/ssao.cpp), which is
// what --threads 0, --break-pixel, --scalar-shaders and the labs run, and the engine's
// vectorised copy (engine/simd/), 16 pixels at a time on AVX-512, which reproduces it bit
// for bit. Every frame re-runs the scalar shader on a sample of pixels and compares: if they
// differ (shaders_cpp/ssao.cpp was edited), the frame is redone with the scalar shader.
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/gtao.hpp"
#include "shaders_cpp/ssao.hpp"
#include "simd/ssao_wide.hpp"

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

// The instruction set the vectorised SSAO runs on for this frame, or none for the scalar shader.
std::optional<simd::Isa> ssao_isa(const RenderSettings& s) {
    if (s.ssao.method != AoMethod::Kernel) return {};
    // The gathers address the position buffer with 32-bit offsets.
    if (static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height) * 4 >= (1ull << 31)) return {};
    return vector_isa(s, "ssao");
}

simd::SsaoWideFrame wide_frame(const FrameBuffers& b, const shaders::SsaoUniforms& u, ImageR32F& out) {
    simd::SsaoWideFrame f;
    f.position = &b.position->data()->x;
    f.normal = &b.normal->data()->x;
    f.view_z = b.ssao_view_z->data();
    f.width = b.position->width();
    f.height = b.position->height();
    f.kernel = &u.kernel->front().x;
    f.kernel_size = static_cast<int>(u.kernel->size());
    f.noise = &u.noise->front().x;
    std::memcpy(f.projection, &u.projection[0][0], sizeof(f.projection));
    f.radius = u.radius;
    f.bias = u.bias;
    f.center_offset = u.center_offset;
    f.pixel_step = u.pixel_step;
    f.out = out.data();
    f.out_width = out.width();
    f.out_height = out.height();
    return f;
}

class SsaoPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"ssao", {"position", "normal", "ssao_noise"}, {{"ssao", "r32f"}}, {}};
        if (frame.settings.ssao.method == AoMethod::Kernel) d.inputs.emplace_back("ssao_kernel");
        if (ssao_isa(frame.settings)) {
            d.outputs.push_back({"ssao_view_z", "r32f"});
            d.always_written.emplace_back("ssao_view_z");
        }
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
        b.ssao.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        ImageR32F& ao = *b.ssao;
        if (const auto isa = ssao_isa(frame.settings)) {
            if (step == 1) {
                if (run_vectorised(frame, *isa, u, in, ao)) return;
            } else {
                ImageR32F low((w + 1) / 2, (h + 1) / 2, 1.0f);
                if (run_vectorised(frame, *isa, u, in, low)) {
                    for_each_pixel(frame.pool, w, h, [&](int x, int y) { ao.at(x, y) = upsample_nearest_depth(x, y, low, *b.position); });
                    return;
                }
            }
        }
        frame.report.shader_paths.emplace_back("ssao", "scalar");
        if (step == 1) {
            for_each_pixel(frame.pool, w, h, [&](int x, int y) { ao.at(x, y) = shade(x, y); });
            return;
        }
        ImageR32F low((w + 1) / 2, (h + 1) / 2, 1.0f);
        for_each_pixel(frame.pool, low.width(), low.height(), [&](int i, int j) { low.at(i, j) = shade(2 * i, 2 * j); });
        for_each_pixel(frame.pool, w, h, [&](int x, int y) { ao.at(x, y) = upsample_nearest_depth(x, y, low, *b.position); });
    }

private:
    // AO into `out` (full or half resolution) by the vectorised path; false, with a warning,
    // if it disagrees with the scalar shader, and the caller then runs the scalar shader.
    static bool run_vectorised(FrameContext& frame, simd::Isa isa, const shaders::SsaoUniforms& u,
                               const shaders::SsaoInputs& in, ImageR32F& out) {
        FrameBuffers& b = frame.buffers;
        const int w = b.position->width(), h = b.position->height();
        b.ssao_view_z.emplace(w, h, Uninitialized{});
        constexpr int kBand = 8;
        const auto bands = [](int rows) { return static_cast<std::size_t>((rows + kBand - 1) / kBand); };
        frame.pool.parallel_for(bands(h), [&](std::size_t band) {
            const int y1 = std::min(h, static_cast<int>(band + 1) * kBand);
            for (int y = static_cast<int>(band) * kBand; y < y1; ++y)
                for (int x = 0; x < w; ++x) {
                    const glm::vec4 p = b.position->at(x, y);
                    b.ssao_view_z->at(x, y) = p.w == 0.0f ? -std::numeric_limits<float>::infinity() : p.z;
                }
        });
        const simd::SsaoWideFrame f = wide_frame(b, u, out);
        // Blocks of 64 x 16 AO values: the depth their samples read (a radius around the block)
        // then stays in the core's cache, where whole rows of the screen would not.
        constexpr int kBlockW = 64, kBlockH = 16;
        const int cols = (out.width() + kBlockW - 1) / kBlockW, rows = (out.height() + kBlockH - 1) / kBlockH;
        frame.pool.parallel_for(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), [&](std::size_t k) {
            const int i0 = static_cast<int>(k % static_cast<std::size_t>(cols)) * kBlockW;
            const int j0 = static_cast<int>(k / static_cast<std::size_t>(cols)) * kBlockH;
            simd::ssao_wide_block(isa, f, i0, std::min(out.width(), i0 + kBlockW), j0, std::min(out.height(), j0 + kBlockH));
        });
        const auto scalar_at = [&](int i, int j) { return shaders::ssao_fragment(i * u.pixel_step, j * u.pixel_step, in, u); };
        if (const std::int64_t i = first_mismatch(out, kVectorPathChecks, scalar_at); i >= 0) {
            const auto x = i % out.width() * u.pixel_step, y = i / out.width() * u.pixel_step;
            warn("ssao: the vectorised SSAO (engine/simd/) differs from shaders_cpp/ssao.cpp at pixel (" +
                 std::to_string(x) + ", " + std::to_string(y) +
                 "), (was the shader edited?); this frame uses the scalar shader (--scalar-shaders skips the check)");
            return false;
        }
        frame.report.shader_paths.emplace_back("ssao", simd::isa_name(isa));
        return true;
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_pass() { return std::make_unique<SsaoPass>(); }

}  // namespace tessera
