// Deferred lighting: every covered pixel of the G-buffer, every light, plus ambient x AO:
// shaders_cpp/lighting.cpp, one pixel at a time (--threads 0, --break-pixel, --scalar-shaders)
// or on the CPU's widest lanes, the same source either way.
#include "core/error.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/lighting.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

class LightingPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"lighting", {"position", "normal", "albedo"}, {{"lighting", "rgb32f"}}, {}};
        if (const char* ao = lighting_ao_name(frame.settings)) d.inputs.emplace_back(ao);
        if (frame.scene.uses_emission()) d.inputs.emplace_back("emissive");
        if (frame.scene.uses_occlusion()) d.inputs.emplace_back("occlusion");
        if (frame_brdf(frame.scene, frame.settings) == shaders::BrdfModel::MetallicRoughness) d.inputs.emplace_back("material");
        return d;
    }
    void run(FrameContext& frame, const std::set<std::string>&) override {
        FrameBuffers& b = frame.buffers;
        const int w = frame.settings.width, h = frame.settings.height;
        b.lighting.emplace(w, h, Uninitialized{});  // every pixel is written below, in parallel
        const shaders::LightingUniforms u = lighting_uniforms(frame.scene, frame.camera, frame.settings);
        const shaders::LightingImages g = lighting_images(b, frame.settings);
        const std::optional<simd::Isa> isa = lighting_isa(frame.settings);
        frame.report.shader_paths.emplace_back("lighting", simd::path_name(isa));
        if (!isa) {
            const BreakAt stop = break_at(frame.settings, "lighting");
            for_each_pixel(frame.pool, w, h, [&](int x, int y) {
                bool covered = false;
                const shaders::SurfaceInputs<float> in = shaders::lighting_inputs<float>(g, {x, y, 1, 1}, covered);
                if (!covered) {  // background stays black
                    b.lighting->at(x, y) = glm::vec3(0.0f);
                    return;
                }
                // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
                b.lighting->at(x, y) = (TESSERA_BREAK(stop, x, y), shaders::lighting_fragment<float>(in, u, nullptr));
            });
            return;
        }
        // The band's pixels are checked while they are in cache: the lighting written, and the
        // G-buffer's position and normal read, unless the SSAO pass checked those.
        const bool check_inputs = !frame.check.scanned(CheckedBuffer::Position);
        simd::with_lane_type(isa, [&]<class Float>() {
            for_each_band(frame.pool, w, h, [&](const shaders::Block& band) {
                shaders::lighting_block<Float>(band, g, u, *b.lighting);
                frame.check.scan(b, CheckedBuffer::Lighting, band);
                if (check_inputs) {
                    frame.check.scan(b, CheckedBuffer::Position, band);
                    frame.check.scan(b, CheckedBuffer::Normal, band);
                }
            });
        });
        frame.check.mark_scanned(CheckedBuffer::Lighting);
        frame.check.mark_scanned(CheckedBuffer::Position);
        frame.check.mark_scanned(CheckedBuffer::Normal);
    }

private:
    static std::optional<simd::Isa> lighting_isa(const RenderSettings& s) {
        // The sRGB table and the gathers use 32-bit offsets.
        if (static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height) * 4 >= (1ull << 31)) return {};
        return vector_isa(s, "lighting");
    }
};

}  // namespace

std::unique_ptr<Pass> make_lighting_pass() { return std::make_unique<LightingPass>(); }

}  // namespace tessera
