// The geometry pass: runs the G-buffer vertex shader over every mesh instance, hands the
// triangles to the rasterizer, and runs the fragment shader for each fragment that passes
// the depth test, writing only the targets the frame needs.
// (Which varyings, and the vertex stage: pipeline/passes/geometry_stage.hpp.)
#include <algorithm>
#include <cstring>

#include "core/error.hpp"
#include "pipeline/passes/draw_order.hpp"
#include "pipeline/passes/geometry_stage.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "raster/rasterizer.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "simd/dispatch.hpp"
#include "simd/stream.hpp"

namespace tessera {
namespace {

// Pixels x .. x + count - 1 of row y of one target: its clear value. A value of zero bytes is
// written by whole vectors (GCC compiles fill_n of a 12-byte vec3 to two stores per texel),
// its whole cache lines without reading them first (simd/stream.hpp): the Cornell box's view
// is half background, and on 1 thread the G-buffer pass takes 0.97x as long as with memset at
// 720p, 0.94x at 1080p (docs/performance.md, step 25). The rasterizer fences each tile's stores.
template <class T>
void clear_run(Image<T>* target, int x, int y, int count, const T& value) {
    if (!target) return;
    constexpr T zero{};
    if (std::memcmp(&value, &zero, sizeof(T)) == 0) simd::stream_zero(&target->at(x, y), sizeof(T) * static_cast<std::size_t>(count));
    else std::fill_n(&target->at(x, y), count, value);
}

// Pixels x .. x + count - 1 of row y: the clear values (nothing covers them).
void clear_targets(const shaders::GBufferTargets& t, int x, int y, int count) {
    clear_run(t.position, x, y, count, glm::vec4(0.0f));
    clear_run(t.normal, x, y, count, glm::vec3(0.0f));
    clear_run(t.albedo, x, y, count, glm::u8vec4(0));
    clear_run(t.emissive, x, y, count, glm::vec3(0.0f));
    clear_run(t.occlusion, x, y, count, 1.0f);
    clear_run(t.material, x, y, count, glm::vec2(0.0f, 1.0f));
}

// The tile loop's sink on the fast path: spans of a row's pixels that triangles of one draw
// own, facing the same way, go to the fragment shader's lane instantiation
// (shaders_cpp/gbuffer_entry.inl): each triangle's run is interpolated into the span's inputs,
// then the span is shaded and stored, W pixels at a time whichever triangle owns each.
template <class Float, class Fragment>
struct GBufferSpanSink {
    static constexpr int kSpanInputs = shaders::GBufferSpanInputs::kArrays;
    const Fragment& fragment;  // one fragment at a time: never called while spans take every run
    const std::vector<shaders::GBufferUniforms>& uniforms;
    const VaryingLayout& layout;
    const shaders::GBufferTargets& targets;

    void operator()(const raster::Fragment& f) const { fragment(f); }
    bool joins(const raster::SetupTriangle& a, const raster::SetupTriangle& b) const {
        return a.draw == b.draw && a.front_facing == b.front_facing;
    }
    void shade_run(const raster::FragmentRun& r) const { shaders::gbuffer_run<Float>(run_of(r), uniforms[r.triangle->draw], targets); }
    void add_run(const raster::FragmentRun& r, const raster::SpanScratch& s) const {
        shaders::gbuffer_interpolate<Float>(run_of(r), uniforms[r.triangle->draw], inputs(s));
    }
    void shade_span(const raster::SpanScratch& s, const raster::SetupTriangle& first, int y, int count) const {
        const shaders::GBufferSpan span{s.x, y, count, first.front_facing, layout.slots(), inputs(s)};
        shaders::gbuffer_shade<Float>(span, uniforms[first.draw], targets);
    }

private:
    shaders::GBufferRun run_of(const raster::FragmentRun& r) const {
        shaders::GBufferRun run{r.x, r.y, r.count, r.triangle->front_facing, {r.w[0], r.w[1], r.w[2]}, r.corners, layout.count, layout.slots(), {}};
        if (layout.uv >= 0 && uniforms[r.triangle->draw].textured()) run.gradients = raster::triangle_gradients(*r.triangle);
        return run;
    }
    static shaders::GBufferSpanInputs inputs(const raster::SpanScratch& s) {
        return shaders::GBufferSpanInputs::over(s.data, s.stride, s.x);
    }
};

// Alpha MASK (glTF 3.9.4) in the visibility phase: a masked draw's fragment covers its pixel
// only where the fragment shader's alpha reaches the cutoff (shaders::gbuffer_covers), asked
// before the depth write. Every sink of the pass goes through this, the depth-only one too.
template <class Inner>
constexpr int span_inputs_of() {
    if constexpr (raster::SpanSink<Inner>) return Inner::kSpanInputs;
    else return 0;
}

template <class Inner>
struct MaskedSink {
    const Inner& inner;
    const std::vector<shaders::GBufferUniforms>& uniforms;
    const VaryingLayout& layout;
    bool any_masked = true;

    static constexpr int kSpanInputs = span_inputs_of<Inner>();
    void operator()(const raster::Fragment& f) const { inner(f); }
    bool joins(const raster::SetupTriangle& a, const raster::SetupTriangle& b) const
        requires raster::SpanSink<Inner>
    {
        return inner.joins(a, b);
    }
    void shade_run(const raster::FragmentRun& r) const
        requires raster::SpanSink<Inner>
    {
        inner.shade_run(r);
    }
    void add_run(const raster::FragmentRun& r, const raster::SpanScratch& s) const
        requires raster::SpanSink<Inner>
    {
        inner.add_run(r, s);
    }
    void shade_span(const raster::SpanScratch& s, const raster::SetupTriangle& first, int y, int count) const
        requires raster::SpanSink<Inner>
    {
        inner.shade_span(s, first, y, count);
    }
    bool tests_coverage(std::uint32_t draw) const { return uniforms[draw].alpha_mask; }
    bool tests_any_coverage() const { return any_masked; }
    bool covers(const raster::Fragment& f) const {
        const shaders::GBufferUniforms& u = uniforms[f.draw];
        return shaders::gbuffer_covers(layout.interpolate(f, u), u);
    }
};

template <class Inner>
MaskedSink<Inner> masked(const Inner& inner, const std::vector<shaders::GBufferUniforms>& u, const VaryingLayout& layout) {
    return {inner, u, layout, std::any_of(u.begin(), u.end(), [](const shaders::GBufferUniforms& d) { return d.alpha_mask; })};
}

class GBufferPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"gbuffer", {}, {{"depth", "r32f"}, {"position", "rgba32f"}, {"normal", "rgb32f"}, {"albedo", "rgba8_srgb"}}, {"depth"}};
        if (frame.scene.uses_emission()) d.outputs.push_back({"emissive", "rgb32f"});
        if (frame.scene.uses_occlusion()) d.outputs.push_back({"occlusion", "r32f"});
        if (frame_brdf(frame.scene, frame.settings) == shaders::BrdfModel::MetallicRoughness) d.outputs.push_back({"material", "rg32f"});
        return d;
    }

    void run(FrameContext& frame, const std::set<std::string>& out) override {
        const int w = frame.settings.width, h = frame.settings.height;
        FrameBuffers& b = frame.buffers;
        const bool reversed = frame.camera.reversed_depth;
        const float depth_clear = reversed ? 0.0f : 1.0f;
        // Allocated uninitialised: each tile writes every one of its pixels, in parallel, either
        // the fragment shader's output or, where nothing covers it, the clear values.
        b.depth.emplace(w, h, Uninitialized{});
        shaders::GBufferTargets targets;
        if (out.count("position")) targets.position = &b.position.emplace(w, h, Uninitialized{});
        if (out.count("normal")) targets.normal = &b.normal.emplace(w, h, Uninitialized{});
        if (out.count("albedo")) targets.albedo = &b.albedo.emplace(w, h, Uninitialized{});
        if (out.count("emissive")) targets.emissive = &b.emissive.emplace(w, h, Uninitialized{});
        if (out.count("occlusion")) targets.occlusion = &b.occlusion.emplace(w, h, Uninitialized{});
        if (out.count("material")) targets.material = &b.material.emplace(w, h, Uninitialized{});
        auto background = [&](int x, int y, int count) { clear_targets(targets, x, y, count); };

        VaryingLayout layout;
        auto left_out = [&](const char* what, const char* reason) { frame.report.left_out.push_back({what, reason}); };
        if (targets.position) layout.add(layout.position, 3, "view_position");
        else left_out("varying view_position", "no requested output needs it");
        if (targets.normal) layout.add(layout.normal, 3, "view_normal");
        else left_out("varying view_normal", "no requested output needs it");
        // UVs, their derivatives and the texture lookups exist only for textured materials; a
        // masked draw's alpha test reads them (and COLOR_0) whatever the outputs.
        const bool masked_draws = frame.scene.uses_alpha(AlphaMode::Mask);
        if (!frame.scene.uses_textures()) left_out("varying uv0 and texture filtering", "no material has a texture (with TEXCOORD_0)");
        else if (!targets.albedo && !targets.emissive && !targets.occlusion && !targets.material &&
                 !(targets.normal && frame.scene.uses_normal_maps()) && !masked_draws)
            left_out("varying uv0 and texture filtering", "no requested output reads a texture");
        else layout.add(layout.uv, 2, "uv0");
        if (!frame.scene.uses_vertex_colors()) left_out("varying color0", "no mesh has COLOR_0");
        else if (!targets.albedo && !masked_draws) left_out("varying color0", "no requested output reads the albedo");
        else layout.add(layout.color0, 4, "color0");
        if (!masked_draws) left_out("alpha test", "no material has alpha mode MASK");
        if (!frame.scene.uses_normal_maps()) left_out("varying tangent and normal mapping", "no material has a normal texture (with TEXCOORD_0)");
        else if (!targets.normal) left_out("varying tangent and normal mapping", "no requested output reads the normal");
        else layout.add(layout.tangent, 4, "tangent");
        if (!frame.scene.uses_emission()) left_out("buffer emissive", "no material emits");
        if (!frame.scene.uses_occlusion()) left_out("buffer occlusion", "no material has an occlusion texture");
        if (!targets.material)
            left_out("buffer material (metallic, roughness)", frame_brdf(frame.scene, frame.settings) == shaders::BrdfModel::BlinnPhong
                                                                  ? "every material is a rough dielectric: Blinn-Phong lights the frame"
                                                                  : "no requested output needs it");
        frame.report.varyings = layout.names;
        const bool shade = targets.position || targets.normal || targets.albedo || targets.emissive || targets.occlusion || targets.material;

        // The front end (outcodes, window vertices, setup) and the visibility phase run on
        // lanes, or one vertex, triangle and pixel at a time under --break-pixel, --threads 0
        // and --scalar-shaders, as a debugger steps through them.
        const std::optional<simd::Isa> isa = vector_isa(frame.settings, "gbuffer");
        raster::Rasterizer rasterizer({w, h, reversed}, frame.settings.tile, layout.count, frame.pool, &frame.memory);
        rasterizer.set_depth_func(reversed ? raster::DepthFunc::Greater : raster::DepthFunc::Less);
        rasterizer.set_setup_isa(isa);
        frame.report.shader_paths.emplace_back("front_end", simd::path_name(isa));
        std::vector<shaders::GBufferUniforms> uniforms;
        const shaders::BrdfModel brdf = frame_brdf(frame.scene, frame.settings);
        for (const MeshInstance& inst : frame.scene.instances)
            uniforms.push_back(gbuffer_draw_uniforms(frame.scene, frame.settings, frame.camera, inst, brdf));
        // Every draw's vertices, then every draw's triangles, each in one parallel loop.
        const std::size_t draws = frame.scene.instances.size();
        Reservation vertex_memory(&frame.memory);  // (released after the vectors it counts)
        std::vector<TrivialArray<glm::vec4>> clip(draws);
        std::vector<TrivialArray<float>> varyings(draws);
        // Blended surfaces are drawn after lighting, sorted, by the blend pass (blend_pass.cpp).
        std::vector<char> opaque(draws);
        for (std::size_t d = 0; d < draws; ++d)
            opaque[d] = frame.scene.material_of(frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)]).alpha_mode !=
                        AlphaMode::Blend;
        // Each thread takes the draws most likely to be in its tiles' band of rows (draw_order.hpp).
        const std::vector<std::uint32_t> order = screen_order(frame.scene, uniforms, raster::TileGrid{w, h, frame.settings.tile}.rows());
        shade_vertices(frame, uniforms, layout, clip, varyings, vertex_memory, opaque, order);
        std::vector<raster::DrawCall> calls;
        std::vector<std::uint32_t> call_of(draws);  // (draw d's index in calls, where it has one)
        for (std::size_t d = 0; d < draws; ++d) {
            if (!opaque[d]) continue;
            call_of[d] = static_cast<std::uint32_t>(calls.size());
            const MeshInstance& inst = frame.scene.instances[d];
            const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(inst.mesh)];
            const bool cull = frame.settings.cull_back_faces && !uniforms[d].double_sided;
            calls.push_back({static_cast<std::uint32_t>(d),
                             {clip[d], varyings[d], mesh.indices, cull ? raster::CullMode::Back : raster::CullMode::None,
                              periodic_uv(layout, uniforms[d]), raster::front_face_of(inst.mirrored())}});
        }
        std::vector<std::uint32_t> call_order;
        for (const std::uint32_t d : order)
            if (opaque[d]) call_order.push_back(call_of[d]);
        rasterizer.draw_all(calls, call_order);
        // The tiles read the unclipped triangles' corners from `varyings` (raster/setup_list.hpp),
        // which is kept until they are done; the clip positions are not read again.
        calls.clear();
        std::uint64_t clip_bytes = 0;
        for (const TrivialArray<glm::vec4>& c : clip) clip_bytes += c.size() * sizeof(glm::vec4);
        clip = std::vector<TrivialArray<glm::vec4>>();
        vertex_memory.release(clip_bytes);

        const auto& stats = rasterizer.stats();
        if (stats.nonfinite > 0)
            warn(frame.scene.source + ": " + std::to_string(stats.nonfinite) +
                 " triangle(s) with a NaN or infinite vertex position were dropped");
        frame.report.triangles = {stats.submitted, stats.culled, stats.clipped, stats.binned, stats.nonfinite};
        const BreakAt stop = break_at(frame.settings, "gbuffer");
        frame.report.shader_paths.emplace_back("gbuffer_visibility", simd::path_name(isa));
        auto fragment = [&](const raster::Fragment& f) {
            const shaders::GBufferUniforms& u = uniforms[f.draw];
            const shaders::GBufferFragmentIn<float> in = layout.interpolate(f, u);
            // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
            const shaders::GBufferFragmentOut<float> o = (TESSERA_BREAK(stop, f.x, f.y), shaders::gbuffer_fragment<float>(in, u));
            shaders::gbuffer_store(targets, f.x, f.y, o);
        };
        if (!shade) {
            const auto none = [](const raster::Fragment&) {};
            rasterizer.execute_visible(*b.depth, depth_clear, background, masked(none, uniforms, layout), isa);
        } else if (stop.x >= 0) {
            // --break-pixel: shade every fragment that passes the depth test, in order, as a GPU
            // does, so the debugger stops at each one the pixel sees, overdraw included.
            for_each_pixel(frame.pool, w, h, [&](int x, int y) { b.depth->at(x, y) = depth_clear, background(x, y, 1); });
            rasterizer.execute(*b.depth, masked(fragment, uniforms, layout));
        } else if (!isa) {
            rasterizer.execute_visible(*b.depth, depth_clear, background, masked(fragment, uniforms, layout), isa);
        } else {
            simd::with_lane_type(isa, [&]<class Float>() {
                const GBufferSpanSink<Float, decltype(fragment)> sink{fragment, uniforms, layout, targets};
                rasterizer.execute_visible(*b.depth, depth_clear, background, masked(sink, uniforms, layout), isa);
            });
        }
        if (shade) frame.report.shader_paths.emplace_back("gbuffer_shading", simd::path_name(isa));
    }

private:
    // Texture coordinates wrap: under REPEAT (period 1) or MIRRORED_REPEAT (period 2) each
    // triangle's UVs may be shifted near zero before interpolation (raster::PeriodicVarying),
    // which keeps their fractional part when they are huge. CLAMP_TO_EDGE forbids it.
    static std::vector<raster::PeriodicVarying> periodic_uv(const VaryingLayout& layout, const shaders::GBufferUniforms& u) {
        std::vector<raster::PeriodicVarying> out;
        if (layout.uv < 0) return out;
        for (int axis = 0; axis < 2; ++axis) {
            float period = 1.0f;
            for (const shaders::TextureBinding* t :
                 {&u.base_color_texture, &u.emissive_texture, &u.occlusion_texture, &u.metallic_roughness_texture, &u.normal_texture}) {
                if (!*t) continue;
                const Wrap wrap = axis == 0 ? t->sampler.wrap_s : t->sampler.wrap_t;
                period = wrap == Wrap::ClampToEdge ? 0.0f : (wrap == Wrap::MirroredRepeat && period > 0.0f ? 2.0f : period);
                if (period == 0.0f) break;
            }
            if (period > 0.0f && u.textured()) out.push_back({layout.uv + axis, period});
        }
        return out;
    }
};

}  // namespace

std::unique_ptr<Pass> make_gbuffer_pass() { return std::make_unique<GBufferPass>(); }

}  // namespace tessera
