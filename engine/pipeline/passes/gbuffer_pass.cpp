// The geometry pass: runs the G-buffer vertex shader over every mesh instance, hands the
// triangles to the rasterizer, and runs the fragment shader for each fragment that passes
// the depth test, writing only the targets the frame needs.
//
// Varyings are packed into a flat float array whose layout depends on what is needed:
// a depth-only frame interpolates nothing, an untextured scene no UVs.
#include <algorithm>
#include <atomic>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>

#include "core/color.hpp"
#include "core/error.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/passes/vector_path.hpp"
#include "raster/rasterizer.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "simd/gbuffer_wide.hpp"

namespace tessera {
namespace {

struct VaryingLayout {
    int position = -1, normal = -1, uv = -1;  // float offsets, -1 = not interpolated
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
    }
    // The fragment's varyings, interpolated here from the corners with the rasterizer's formula
    // (the same bits as Fragment::varyings): reading back the rasterizer's freshly stored
    // array stalls on store-to-load forwarding, and most frames need only some of them.
    shaders::GBufferVaryings interpolate(const raster::Fragment& f) const {
        const auto n = static_cast<std::size_t>(count);
        const float w0 = f.barycentric[0], w1 = f.barycentric[1], w2 = f.barycentric[2];
        const float* c = f.corners;
        auto at = [&](int k) {
            const auto i = static_cast<std::size_t>(k);
            return w0 * c[i] + w1 * c[n + i] + w2 * c[2 * n + i];
        };
        shaders::GBufferVaryings v{glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f), glm::vec2(0.0f)};
        if (position >= 0) v.view_position = glm::vec3(at(position), at(position + 1), at(position + 2));
        if (normal >= 0) v.view_normal = glm::vec3(at(normal), at(normal + 1), at(normal + 2));
        if (uv >= 0) v.uv = glm::vec2(at(uv), at(uv + 1));
        return v;
    }
};

// The targets a frame writes (null where it does not need one), and how a fragment shader's
// output is stored in them: the albedo as 8-bit sRGB (GL_SRGB8_ALPHA8), the position with w = 1.
struct Targets {
    ImageRGBA32F* position = nullptr;
    ImageRGB32F* normal = nullptr;
    ImageRGBA8* albedo = nullptr;
    ImageRGB32F* emissive = nullptr;

    static glm::u8vec4 encode(const glm::vec4& c) {
        return {linear_to_srgb8(c.r), linear_to_srgb8(c.g), linear_to_srgb8(c.b), unorm8(c.a)};
    }
    void store(int x, int y, const shaders::GBufferFragmentOutput& o) const {
        if (position) position->at(x, y) = glm::vec4(o.view_position, 1.0f);
        if (normal) normal->at(x, y) = o.view_normal;
        if (albedo) albedo->at(x, y) = encode(o.albedo);
        if (emissive) emissive->at(x, y) = o.emissive;
    }
    // Pixels x .. x + count - 1 of row y: the clear values (nothing covers them).
    void clear(int x, int y, int count) const {
        if (position) std::fill_n(&position->at(x, y), count, glm::vec4(0.0f));
        if (normal) std::fill_n(&normal->at(x, y), count, glm::vec3(0.0f));
        if (albedo) std::fill_n(&albedo->at(x, y), count, glm::u8vec4(0));
        if (emissive) std::fill_n(&emissive->at(x, y), count, glm::vec3(0.0f));
    }
    // Whether (x, y) holds exactly the bits store(x, y, o) would write.
    bool holds(int x, int y, const shaders::GBufferFragmentOutput& o) const {
        auto same = [](const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
        return (!position || same(position->at(x, y), glm::vec4(o.view_position, 1.0f))) &&
               (!normal || same(normal->at(x, y), o.view_normal)) && (!albedo || same(albedo->at(x, y), encode(o.albedo))) &&
               (!emissive || same(emissive->at(x, y), o.emissive));
    }
};

// The vectorised shading of whole owner runs (simd/gbuffer_wide), for draws without textures:
// their albedo and emissive are the material's constants, and the position and normal are
// interpolated on lanes. On a sparse grid of pixels (one in 256) it also runs gbuffer_fragment
// and compares bits, so that an edited shader is noticed (`mismatch`) and the pass redone with it.
class RunShading {
public:
    RunShading(simd::Isa isa, const std::vector<shaders::GBufferUniforms>& uniforms, const VaryingLayout& layout,
               const Targets& targets)
        : isa_(isa), uniforms_(uniforms), layout_(layout), targets_(targets) {
        for (const shaders::GBufferUniforms& u : uniforms)
            constants_.push_back({u.base_color_texture == nullptr && u.emissive_texture == nullptr, Targets::encode(u.base_color),
                                  u.emissive});
    }

    bool shade_run(const raster::FragmentRun& r) const {
        const raster::SetupTriangle& t = *r.triangle;
        const DrawConstants& k = constants_[t.draw];
        if (!k.untextured) return false;
        const shaders::GBufferUniforms& u = uniforms_[t.draw];
        simd::GBufferWideRow row;
        for (int i = 0; i < 3; ++i) row.w[i] = r.w[i];
        row.corners = r.corners;
        row.stride = layout_.count;
        row.count = r.count;
        row.flip_normal = u.double_sided && !t.front_facing;
        if (targets_.position) row.position = layout_.position, row.position_out = &targets_.position->at(r.x, r.y).x;
        if (targets_.normal) row.normal = layout_.normal, row.normal_out = &targets_.normal->at(r.x, r.y).x;
        simd::gbuffer_wide_row(isa_, row);
        if (targets_.albedo) std::fill_n(&targets_.albedo->at(r.x, r.y), r.count, k.albedo);
        if (targets_.emissive) std::fill_n(&targets_.emissive->at(r.x, r.y), r.count, k.emissive);
        check(r, u);
        return true;
    }

    bool mismatch() const { return mismatch_.load(std::memory_order_relaxed); }

private:
    struct DrawConstants {
        bool untextured;
        glm::u8vec4 albedo;
        glm::vec3 emissive;
    };

    // The checked pixels: every 8th row, every 32nd pixel, shifted by 13 from one checked row
    // to the next (a fixed set, so the result does not depend on tiles or threads; 3 600 pixels
    // at 1280x720).
    void check(const raster::FragmentRun& r, const shaders::GBufferUniforms& u) const {
        if ((r.y & 7) != 0) return;
        const int phase = ((r.y >> 3) * 13) & 31;
        float interpolated[raster::kMaxVaryings];
        const auto nv = static_cast<std::size_t>(layout_.count);
        for (int i = (phase - r.x) & 31; i < r.count; i += 32) {
            const raster::Fragment f = raster::make_fragment(*r.triangle, r.x + i, r.y, r.depth[i], r.w[0][i], r.w[1][i],
                                                             r.w[2][i], r.corners, nv, interpolated);
            const shaders::GBufferFragmentOutput o = shaders::gbuffer_fragment({layout_.interpolate(f), f.front_facing}, u);
            if (!targets_.holds(f.x, f.y, o)) mismatch_.store(true, std::memory_order_relaxed);
        }
    }

    simd::Isa isa_;
    const std::vector<shaders::GBufferUniforms>& uniforms_;
    const VaryingLayout& layout_;
    Targets targets_;
    std::vector<DrawConstants> constants_;
    mutable std::atomic<bool> mismatch_{false};
};

// The tile loop's sink with run shading: whole owner runs on lanes, and one fragment at a time
// through the shader for the runs RunShading leaves (textured draws).
template <class Fragment>
struct GBufferSink {
    const Fragment& fragment;
    const RunShading& runs;
    void operator()(const raster::Fragment& f) const { fragment(f); }
    bool shade_run(const raster::FragmentRun& r) const { return runs.shade_run(r); }
};

class GBufferPass final : public Pass {
public:
    PassDesc describe(const FrameContext& frame) const override {
        PassDesc d{"gbuffer", {}, {{"depth", "r32f"}, {"position", "rgba32f"}, {"normal", "rgb32f"}, {"albedo", "rgba8_srgb"}}, {"depth"}};
        if (frame.scene.uses_emission()) d.outputs.push_back({"emissive", "rgb32f"});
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
        Targets targets;
        if (out.count("position")) targets.position = &b.position.emplace(w, h, Uninitialized{});
        if (out.count("normal")) targets.normal = &b.normal.emplace(w, h, Uninitialized{});
        if (out.count("albedo")) targets.albedo = &b.albedo.emplace(w, h, Uninitialized{});
        if (out.count("emissive")) targets.emissive = &b.emissive.emplace(w, h, Uninitialized{});
        auto background = [&](int x, int y, int count) { targets.clear(x, y, count); };

        VaryingLayout layout;
        if (targets.position) layout.add(layout.position, 3, "view_position");
        if (targets.normal) layout.add(layout.normal, 3, "view_normal");
        if ((targets.albedo || targets.emissive) && frame.scene.uses_textures()) layout.add(layout.uv, 2, "uv0");
        frame.report.varyings = layout.names;
        const bool shade = targets.position || targets.normal || targets.albedo || targets.emissive;

        raster::Rasterizer rasterizer({w, h, reversed}, frame.settings.tile, layout.count, frame.pool);
        rasterizer.set_depth_func(reversed ? raster::DepthFunc::Greater : raster::DepthFunc::Less);
        std::vector<shaders::GBufferUniforms> uniforms;
        for (const MeshInstance& inst : frame.scene.instances)
            uniforms.push_back(draw_uniforms(frame, inst));
        // Every draw's vertices, then every draw's triangles, each in one parallel loop.
        const std::size_t draws = frame.scene.instances.size();
        std::vector<std::vector<glm::vec4>> clip(draws);
        std::vector<std::vector<float>> varyings(draws);
        shade_vertices(frame, uniforms, layout, clip, varyings);
        std::vector<raster::DrawCall> calls;
        for (std::size_t d = 0; d < draws; ++d) {
            const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)];
            const bool cull = frame.settings.cull_back_faces && !uniforms[d].double_sided;
            calls.push_back({static_cast<std::uint32_t>(d),
                             {clip[d], varyings[d], mesh.indices, cull ? raster::CullMode::Back : raster::CullMode::None,
                              periodic_uv(layout, uniforms[d])}});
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
            const shaders::GBufferFragmentInput in{layout.interpolate(f), f.front_facing};
            const shaders::GBufferFragmentOutput o = (TESSERA_BREAK(stop, f.x, f.y), shaders::gbuffer_fragment(in, u));
            targets.store(f.x, f.y, o);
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
            frame.report.shader_paths.emplace_back("gbuffer_shading", "scalar");
        } else {
            const RunShading runs(*isa, uniforms, layout, targets);
            rasterizer.execute_visible(*b.depth, depth_clear, background, GBufferSink<decltype(fragment)>{fragment, runs}, isa);
            if (runs.mismatch()) {
                warn("gbuffer: the vectorised G-buffer shading (engine/simd/) differs from shaders_cpp/gbuffer.cpp "
                     "(was the shader edited?); this frame uses the scalar shader (--scalar-shaders skips the check)");
                rasterizer.execute_visible(*b.depth, depth_clear, background, fragment, isa);
            }
            frame.report.shader_paths.emplace_back("gbuffer_shading", runs.mismatch() ? "scalar" : simd::isa_name(*isa));
        }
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
            for (const Texture* t : {u.base_color_texture, u.emissive_texture}) {
                if (t == nullptr) continue;
                const Wrap wrap = axis == 0 ? t->wrap_s : t->wrap_t;
                period = wrap == Wrap::ClampToEdge ? 0.0f : (wrap == Wrap::MirroredRepeat && period > 0.0f ? 2.0f : period);
                if (period == 0.0f) break;
            }
            if (period > 0.0f && (u.base_color_texture || u.emissive_texture)) out.push_back({layout.uv + axis, period});
        }
        return out;
    }

    static shaders::GBufferUniforms draw_uniforms(const FrameContext& frame, const MeshInstance& inst) {
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(inst.mesh)];
        const Material& mat = frame.scene.material_of(mesh);
        shaders::GBufferUniforms u;
        // Composed in double: for geometry 10^5 m from the origin seen from 1 m away, the two
        // large translations cancel exactly instead of leaving float rounding (~8 mm) behind.
        u.model_view = frame.settings.camera_relative ? glm::mat4(frame.camera.view_d * glm::dmat4(inst.world))
                                                      : frame.camera.view * inst.world;
        u.normal_matrix = glm::inverseTranspose(glm::mat3(u.model_view));
        u.projection = frame.camera.projection;
        u.base_color = mat.base_color;
        if (mat.base_color_texture >= 0 && !mesh.uv0.empty())
            u.base_color_texture = &frame.scene.textures[static_cast<std::size_t>(mat.base_color_texture)];
        u.emissive = mat.emissive;
        if (mat.emissive_texture >= 0 && !mesh.uv0.empty())
            u.emissive_texture = &frame.scene.textures[static_cast<std::size_t>(mat.emissive_texture)];
        u.double_sided = mat.double_sided;
        return u;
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
                const shaders::GBufferVertexInput in{mesh.positions[i], mesh.normals[i],
                                                     mesh.uv0.empty() ? glm::vec2(0.0f) : mesh.uv0[i]};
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
