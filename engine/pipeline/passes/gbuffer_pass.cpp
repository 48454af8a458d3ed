// The geometry pass: runs the G-buffer vertex shader over every mesh instance, hands the
// triangles to the rasterizer, and runs the fragment shader for each fragment that passes
// the depth test, writing only the targets the frame needs.
//
// Varyings are packed into a flat float array whose layout depends on what is needed:
// a depth-only frame interpolates nothing, an untextured scene no UVs.
#include <algorithm>
#include <cstring>

#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "raster/rasterizer.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

struct VaryingLayout {
    int position = -1, normal = -1, uv = -1, color0 = -1;  // float offsets, -1 = not interpolated
    int count = 0;
    std::vector<std::string> names;

    void add(int& slot, int size, const char* name) {
        slot = count;
        count += size;
        names.emplace_back(name);
    }
    void pack(const shaders::GBufferVaryings& v, float* out) const {
        if (position >= 0) for (int i = 0; i < 3; ++i) out[position + i] = v.view_position[i];
        if (normal >= 0) for (int i = 0; i < 3; ++i) out[normal + i] = v.view_normal[i];
        if (uv >= 0) for (int i = 0; i < 2; ++i) out[uv + i] = v.uv[i];
        if (color0 >= 0) for (int i = 0; i < 4; ++i) out[color0 + i] = v.color0[i];
    }
    // The fragment shader's input, interpolated here from the corners with the rasterizer's
    // formula (the same bits as Fragment::varyings): reading back the rasterizer's freshly
    // stored array stalls on store-to-load forwarding, and most frames need only some of them.
    shaders::GBufferFragmentIn<float> interpolate(const raster::Fragment& f, bool textured) const {
        const auto n = static_cast<std::size_t>(count);
        auto at = [&](int k) {
            return raster::interpolate_varying(f.barycentric[0], f.barycentric[1], f.barycentric[2], f.corners, n, static_cast<std::size_t>(k));
        };
        shaders::GBufferFragmentIn<float> in{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f}, f.front_facing};
        if (position >= 0) in.view_position = {at(position), at(position + 1), at(position + 2)};
        if (normal >= 0) in.view_normal = {at(normal), at(normal + 1), at(normal + 2)};
        if (uv >= 0 && textured) {
            in.uv = {at(uv), at(uv + 1)};
            const shaders::TriangleGradients g = raster::triangle_gradients(*f.triangle);
            const float* c = f.corners;
            auto d = [&](int k, const float (&dq)[3], float v) {
                return shaders::interpolate_derivative(f.barycentric[0], f.barycentric[1], f.barycentric[2], dq, g.clip_w, c[k],
                                                       c[count + k], c[2 * count + k], v);
            };
            in.uv_dx = {d(uv, g.dq_dx, in.uv.x), d(uv + 1, g.dq_dx, in.uv.y)};
            in.uv_dy = {d(uv, g.dq_dy, in.uv.x), d(uv + 1, g.dq_dy, in.uv.y)};
        }
        if (color0 >= 0) in.color0 = {at(color0), at(color0 + 1), at(color0 + 2), at(color0 + 3)};
        return in;
    }
};

// Pixels x .. x + count - 1 of row y: the clear values (nothing covers them).
void clear_targets(const shaders::GBufferTargets& t, int x, int y, int count) {
    if (t.position) std::fill_n(&t.position->at(x, y), count, glm::vec4(0.0f));
    if (t.normal) std::fill_n(&t.normal->at(x, y), count, glm::vec3(0.0f));
    if (t.albedo) std::fill_n(&t.albedo->at(x, y), count, glm::u8vec4(0));
    if (t.emissive) std::fill_n(&t.emissive->at(x, y), count, glm::vec3(0.0f));
    if (t.occlusion) std::fill_n(&t.occlusion->at(x, y), count, 1.0f);
}

// The tile loop's sink on the fast path: each run of pixels one triangle owns goes to the
// fragment shader's lane instantiation (shaders_cpp/gbuffer.cpp), which interpolates the
// varyings it needs from the corners, shades and stores.
template <class Float, class Fragment>
struct GBufferRunSink {
    const Fragment& fragment;  // one fragment at a time: never called while shade_run takes every run
    const std::vector<shaders::GBufferUniforms>& uniforms;
    const VaryingLayout& layout;
    const shaders::GBufferTargets& targets;

    void operator()(const raster::Fragment& f) const { fragment(f); }
    bool shade_run(const raster::FragmentRun& r) const {
        shaders::GBufferRun run{r.x, r.y, r.count, r.triangle->front_facing, {r.w[0], r.w[1], r.w[2]}, r.corners, layout.count,
                                layout.position, layout.normal, layout.uv, layout.color0, {}};
        if (layout.uv >= 0 && uniforms[r.triangle->draw].textured()) run.gradients = raster::triangle_gradients(*r.triangle);
        shaders::gbuffer_run<Float>(run, uniforms[r.triangle->draw], targets);
        return true;
    }
};

class GBufferPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"gbuffer", {}, {{"depth", "r32f"}, {"position", "rgba32f"}, {"normal", "rgb32f"}, {"albedo", "rgba8_srgb"}}, {"depth"}};
        if (frame.scene.uses_emission()) d.outputs.push_back({"emissive", "rgb32f"});
        if (frame.scene.uses_occlusion()) d.outputs.push_back({"occlusion", "r32f"});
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
        auto background = [&](int x, int y, int count) { clear_targets(targets, x, y, count); };

        VaryingLayout layout;
        auto left_out = [&](const char* what, const char* reason) { frame.report.left_out.push_back({what, reason}); };
        if (targets.position) layout.add(layout.position, 3, "view_position");
        else left_out("varying view_position", "no requested output needs it");
        if (targets.normal) layout.add(layout.normal, 3, "view_normal");
        else left_out("varying view_normal", "no requested output needs it");
        // UVs, their derivatives and the texture lookups exist only for textured materials.
        if (!frame.scene.uses_textures()) left_out("varying uv0 and texture filtering", "no material has a texture (with TEXCOORD_0)");
        else if (!targets.albedo && !targets.emissive && !targets.occlusion)
            left_out("varying uv0 and texture filtering", "no requested output reads a texture");
        else layout.add(layout.uv, 2, "uv0");
        if (!frame.scene.uses_vertex_colors()) left_out("varying color0", "no mesh has COLOR_0");
        else if (!targets.albedo) left_out("varying color0", "no requested output reads the albedo");
        else layout.add(layout.color0, 4, "color0");
        if (!frame.scene.uses_emission()) left_out("buffer emissive", "no material emits");
        if (!frame.scene.uses_occlusion()) left_out("buffer occlusion", "no material has an occlusion texture");
        frame.report.varyings = layout.names;
        const bool shade = targets.position || targets.normal || targets.albedo || targets.emissive || targets.occlusion;

        raster::Rasterizer rasterizer({w, h, reversed}, frame.settings.tile, layout.count, frame.pool);
        rasterizer.set_depth_func(reversed ? raster::DepthFunc::Greater : raster::DepthFunc::Less);
        std::vector<shaders::GBufferUniforms> uniforms;
        for (const MeshInstance& inst : frame.scene.instances)
            uniforms.push_back(gbuffer_draw_uniforms(frame.scene, frame.settings, frame.camera, inst));
        // Every draw's vertices, then every draw's triangles, each in one parallel loop.
        const std::size_t draws = frame.scene.instances.size();
        std::vector<std::vector<glm::vec4>> clip(draws);
        std::vector<std::vector<float>> varyings(draws);
        shade_vertices(frame, uniforms, layout, clip, varyings);
        std::vector<raster::DrawCall> calls;
        for (std::size_t d = 0; d < draws; ++d) {
            const MeshInstance& inst = frame.scene.instances[d];
            const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(inst.mesh)];
            const bool cull = frame.settings.cull_back_faces && !uniforms[d].double_sided;
            calls.push_back({static_cast<std::uint32_t>(d),
                             {clip[d], varyings[d], mesh.indices, cull ? raster::CullMode::Back : raster::CullMode::None,
                              periodic_uv(layout, uniforms[d]), raster::front_face_of(inst.mirrored())}});
        }
        rasterizer.draw_all(calls);

        const auto& stats = rasterizer.stats();
        if (stats.nonfinite > 0)
            warn(frame.scene.source + ": " + std::to_string(stats.nonfinite) +
                 " triangle(s) with a NaN or infinite vertex position were dropped");
        frame.report.triangles = {stats.submitted, stats.culled, stats.clipped, stats.binned, stats.nonfinite};
        const BreakAt stop = break_at(frame.settings, "gbuffer");
        const std::optional<simd::Isa> isa = vector_isa(frame.settings, "gbuffer");  // none under --break-pixel
        frame.report.shader_paths.emplace_back("gbuffer_visibility", isa ? simd::isa_name(*isa) : "scalar");
        auto fragment = [&](const raster::Fragment& f) {
            const shaders::GBufferUniforms& u = uniforms[f.draw];
            const shaders::GBufferFragmentIn<float> in = layout.interpolate(f, u.textured());
            // One line: at --break-pixel, `finish` returns here and `step` enters the shader.
            const shaders::GBufferFragmentOut<float> o = (TESSERA_BREAK(stop, f.x, f.y), shaders::gbuffer_fragment<float>(in, u));
            shaders::gbuffer_store(targets, f.x, f.y, o);
        };
        if (!shade) {
            rasterizer.execute_visible(*b.depth, depth_clear, background, [](const raster::Fragment&) {}, isa);
        } else if (stop.x >= 0) {
            // --break-pixel: shade every fragment that passes the depth test, in order, as a GPU
            // does, so the debugger stops at each one the pixel sees, overdraw included.
            for_each_pixel(frame.pool, w, h, [&](int x, int y) { b.depth->at(x, y) = depth_clear, background(x, y, 1); });
            rasterizer.execute(*b.depth, fragment);
        } else if (!isa) {
            rasterizer.execute_visible(*b.depth, depth_clear, background, fragment, isa);
        } else {
            simd::with_lane_type(isa, [&]<class Float>() {
                const GBufferRunSink<Float, decltype(fragment)> sink{fragment, uniforms, layout, targets};
                rasterizer.execute_visible(*b.depth, depth_clear, background, sink, isa);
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
            for (const shaders::TextureBinding* t : {&u.base_color_texture, &u.emissive_texture, &u.occlusion_texture}) {
                if (!*t) continue;
                const Wrap wrap = axis == 0 ? t->sampler.wrap_s : t->sampler.wrap_t;
                period = wrap == Wrap::ClampToEdge ? 0.0f : (wrap == Wrap::MirroredRepeat && period > 0.0f ? 2.0f : period);
                if (period == 0.0f) break;
            }
            if (period > 0.0f && u.textured()) out.push_back({layout.uv + axis, period});
        }
        return out;
    }

    // The vertex stage: every vertex of every draw, in parallel (each is independent), in
    // chunks that never span two draws.
    static void shade_vertices(FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms,
                               const VaryingLayout& layout, std::vector<std::vector<glm::vec4>>& clip,
                               std::vector<std::vector<float>>& varyings) {
        constexpr std::size_t kChunk = 4096;
        const auto nv = static_cast<std::size_t>(layout.count);
        std::vector<std::pair<std::size_t, std::size_t>> items;  // (draw, first vertex)
        for (std::size_t d = 0; d < clip.size(); ++d) {
            const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
            clip[d].resize(mesh.positions.size());
            varyings[d].resize(mesh.positions.size() * nv);
            for (std::size_t i = 0; i < mesh.positions.size(); i += kChunk) items.emplace_back(d, i);
        }
        frame.pool.parallel_for(items.size(), [&](std::size_t k) {
            const auto [d, first] = items[k];
            const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
            for (std::size_t i = first; i < std::min(mesh.positions.size(), first + kChunk); ++i) {
                const shaders::GBufferVertexInput in{mesh.positions[i], mesh.normals[i], mesh.uv0.empty() ? glm::vec2(0.0f) : mesh.uv0[i],
                                                     mesh.colors0.empty() ? glm::vec4(1.0f) : mesh.colors0[i]};
                const shaders::GBufferVertexOutput o = shaders::gbuffer_vertex(in, uniforms[d]);
                clip[d][i] = o.clip_position;
                layout.pack(o.varyings, varyings[d].data() + i * nv);
            }
        });
    }
};

}  // namespace

std::unique_ptr<Pass> make_gbuffer_pass() { return std::make_unique<GBufferPass>(); }

}  // namespace tessera
