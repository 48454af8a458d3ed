// Screen-space ambient occlusion: the SSAO (or GTAO) shader for every pixel of the G-buffer,
// or, at half resolution, for every other pixel and then upsampled by depth.
//
// The kernel SSAO is one shader source (shaders_cpp/ssao.cpp) with two kinds of
// instantiation: one pixel at a time (--threads 0, --break-pixel, --scalar-shaders, the
// trace) and 4, 8 or 16 pixels in lockstep on the CPU's widest vector unit. Both are the same
// code, so they give the same bits; frame.json's shader_paths says which ran.
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "shaders_cpp/gtao.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_raymarch.hpp"
#include "shaders_cpp/ssao_upsample.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

// The lane type the kernel SSAO runs on this frame (none: one pixel at a time).
std::optional<simd::Isa> ssao_isa(const RenderSettings& s) {
    // The depth reads are gathers with 32-bit offsets (GTAO's, of 4-float position texels).
    const std::uint64_t texels = static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height);
    if (texels * (s.ssao.method == AoMethod::Gtao ? 4u : 1u) >= (1ull << 31)) return {};
    return vector_isa(s, "ssao");
}

// The lane type this frame's SSAO shader runs on, as the frame report records it (none: one
// pixel at a time, where --break-pixel can stop). Each method's run_* below calls its scalar
// instantiation on the line with TESSERA_BREAK itself, not through a shared helper, so that
// one `step` in gdb from the stop enters the shader (docs/debugging.md; debugger.break_in_ssao).
std::optional<simd::Isa> ssao_path(FrameContext& frame) {
    const std::optional<simd::Isa> isa = ssao_isa(frame.settings);
    frame.report.shader_paths.emplace_back("ssao", simd::path_name(isa));
    return isa;
}

// fn(block) for every band of the AO grid `out`, in parallel: whole rows, as every screen pass
// runs. Blocks of 64 x 16 cells, which kept the depth the samples read (a radius around the
// block) in the core's cache, were slower: at 1920x1080 SSAO-16 on 1 thread they took 1.09x
// the time of bands, which read the G-buffer's position and normal along whole rows
// (docs/performance.md, step 27). Each band's pixels of the position and normal, which the
// shader has just read, and of the AO it wrote (at full resolution) are then checked.
template <class Fn>
void for_each_ao_band(FrameContext& frame, const ImageR32F& out, int step, const Fn& fn) {
    for_each_band(frame.pool, out.width(), out.height(), [&](const shaders::Block& cells) {
        const shaders::Block block{cells.i_begin, cells.i_end, cells.j_begin, cells.j_end, step};
        fn(block);
        const shaders::Block pixels{block.i_begin * step, block.i_end * step, block.j_begin * step, block.j_end * step, 1};
        frame.check.scan(frame.buffers, CheckedBuffer::Position, pixels);
        frame.check.scan(frame.buffers, CheckedBuffer::Normal, pixels);
        if (step == 1) frame.check.scan(frame.buffers, CheckedBuffer::Ssao, block);
    });
    frame.check.mark_scanned(CheckedBuffer::Position);
    frame.check.mark_scanned(CheckedBuffer::Normal);
    if (step == 1) frame.check.mark_scanned(CheckedBuffer::Ssao);
}

// The depth buffer the samples are compared with: view-space z, -infinity where nothing was drawn.
void make_view_depth(FrameContext& frame) {
    FrameBuffers& b = frame.buffers;
    const int w = b.position->width(), h = b.position->height();
    b.ssao_view_z.emplace(w, h, Uninitialized{});
    for_each_pixel(frame.pool, w, h, [&](int x, int y) {
        b.ssao_view_z->at(x, y) = shaders::view_depth_texel(b.position->at(x, y));
    });
}

// Whether the pass makes the view-depth buffer: the kernel and the ray march compare with it,
// as does the half-resolution upsampling; GTAO alone reads the positions.
bool needs_view_depth(const SsaoSettings& s) { return s.method != AoMethod::Gtao || s.half_resolution; }

class SsaoPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"ssao", {"position", "normal", "ssao_noise"}, {{"ssao", "r32f"}}, {}};
        if (frame.settings.ssao.method == AoMethod::Kernel) d.inputs.emplace_back("ssao_kernel");
        if (needs_view_depth(frame.settings.ssao)) {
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
        b.ssao.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        ImageR32F& ao = *b.ssao;
        Reservation low_memory(&frame.memory);  // (released after `low`, which is declared after it)
        ImageR32F low;
        if (step == 2) {
            low_memory.add(static_cast<std::uint64_t>((w + 1) / 2) * static_cast<std::uint64_t>((h + 1) / 2) * sizeof(float),
                           "the half-resolution AO grid");
            low = ImageR32F((w + 1) / 2, (h + 1) / 2, Uninitialized{});
        }
        ImageR32F& grid = step == 2 ? low : ao;
        if (needs_view_depth(s)) make_view_depth(frame);
        if (s.method == AoMethod::Gtao) run_gtao(frame, grid, step);
        else if (s.method == AoMethod::RayMarch) run_raymarch(frame, grid, step);
        else run_kernel(frame, grid, step);
        if (step == 2) upsample(frame, low, ao);
    }

private:
    // Half resolution: the AO grid to every pixel (shaders_cpp/ssao_upsample.cpp), on the same
    // lanes as the AO itself.
    static void upsample(FrameContext& frame, const ImageR32F& low, ImageR32F& ao) {
        const shaders::UpsampleInputs in{low, *frame.buffers.ssao_view_z};
        const std::optional<simd::Isa> isa = vector_isa(frame.settings, "ssao");
        frame.report.shader_paths.emplace_back("ssao_upsample", simd::path_name(isa));
        if (!isa) {
            for_each_pixel(frame.pool, ao.width(), ao.height(), [&](int x, int y) { ao.at(x, y) = shaders::upsample_nearest_depth(x, y, in); });
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_band(frame.pool, ao.width(), ao.height(), [&](const shaders::Block& band) {
                shaders::upsample_block<Float>(band, in, ao);
                frame.check.scan(frame.buffers, CheckedBuffer::Ssao, band);
            });
        });
        frame.check.mark_scanned(CheckedBuffer::Ssao);
    }

    static void run_kernel(FrameContext& frame, ImageR32F& out, int step) {
        FrameBuffers& b = frame.buffers;
        const shaders::SsaoUniforms u = ssao_uniforms(b, frame.camera, frame.settings);
        const shaders::SsaoInputs in{*b.position, *b.normal, *b.ssao_view_z};
        const std::optional<simd::Isa> isa = ssao_path(frame);
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "ssao");
            for_each_pixel(frame.pool, out.width(), out.height(), [&](int i, int j) {
                const shaders::Invocation<float> pixel{i, j, step, 1};
                // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
                out.at(i, j) = (TESSERA_BREAK(stop, i * step, j * step), shaders::ssao_fragment<float>(pixel, in, u, nullptr));
                // Background then gets ssao_shade's value, as on the lanes (which skip the shader there).
                if (!shaders::ssao_runs<float>(pixel, in)) out.at(i, j) = shaders::ssao_shade<float>(pixel, in, u, nullptr);
            });
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_ao_band(frame, out, step, [&](const shaders::Block& block) { shaders::ssao_block<Float>(block, in, u, out, nullptr); });
        });
    }

    static void run_raymarch(FrameContext& frame, ImageR32F& out, int step) {
        FrameBuffers& b = frame.buffers;
        const SsaoSettings& s = frame.settings.ssao;
        int rays = 1;
        const shaders::RotationTexture rotations = shaders::make_raymarch_rotations(*b.ssao_noise);
        shaders::RayMarchUniforms u{nullptr, &rotations, frame.camera.projection, s.radius, s.bias,
                                    s.thickness > 0.0f ? s.thickness : s.radius, 1};
        shaders::raymarch_budget(s.samples, rays, u.steps);
        const std::vector<glm::vec3> directions = shaders::make_raymarch_directions(rays);
        u.directions = &directions;
        const shaders::SsaoInputs in{*b.position, *b.normal, *b.ssao_view_z};
        const std::optional<simd::Isa> isa = ssao_path(frame);
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "ssao");
            for_each_pixel(frame.pool, out.width(), out.height(), [&](int i, int j) {
                const shaders::Invocation<float> pixel{i, j, step, 1};
                out.at(i, j) = (TESSERA_BREAK(stop, i * step, j * step), shaders::raymarch_fragment<float>(pixel, in, u));
            });
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_ao_band(frame, out, step, [&](const shaders::Block& block) { shaders::raymarch_block<Float>(block, in, u, out); });
        });
    }

    static void run_gtao(FrameContext& frame, ImageR32F& out, int step) {
        FrameBuffers& b = frame.buffers;
        const SsaoSettings& s = frame.settings.ssao;
        shaders::GtaoUniforms g;
        g.noise = &*b.ssao_noise;
        g.projection = frame.camera.projection;
        g.radius = s.radius;
        shaders::gtao_budget(s.samples, g.slices, g.steps);
        const shaders::GtaoInputs in{*b.position, *b.normal};
        const std::optional<simd::Isa> isa = ssao_path(frame);
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "ssao");
            for_each_pixel(frame.pool, out.width(), out.height(), [&](int i, int j) {
                const shaders::Invocation<float> pixel{i, j, step, 1};
                out.at(i, j) = (TESSERA_BREAK(stop, i * step, j * step), shaders::gtao_fragment<float>(pixel, in, g));
            });
            return;
        }
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_ao_band(frame, out, step, [&](const shaders::Block& block) { shaders::gtao_block<Float>(block, in, g, out); });
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_ssao_pass() { return std::make_unique<SsaoPass>(); }

}  // namespace tessera
