// Alpha BLEND (glTF 2.0, 3.9.4): surfaces that let what lies behind them show through cannot
// live in a G-buffer, which holds one surface per pixel. They are drawn after lighting, in a
// forward pass over the lit frame: every blended triangle of the scene, sorted back to front
// by the view-space depth of its centroid, depth-tested against the opaque frame's depth
// buffer without writing it, each fragment shaded by the same G-buffer fragment shader and
// lighting shader as an opaque pixel (its AO is the material's baked AO alone: SSAO sees only
// the opaque depth), and composited over the pixel with the "over" operator,
//     lighting = alpha * colour + (1 - alpha) * lighting   (glBlendFunc(SRC_ALPHA, ONE_MINUS_SRC_ALPHA)).
// Each tile draws its triangles in the sorted order on one thread, so the result does not
// depend on the thread count. Sorting by triangle, not by draw, orders the faces of one mesh
// too; intersecting triangles, which no order can draw right, keep the order of their centroids.
#include <algorithm>
#include <numeric>
#include <string>

#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/geometry_stage.hpp"
#include "pipeline/passes/passes.hpp"
#include "pipeline/view_lights.hpp"
#include "raster/rasterizer.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "shaders_cpp/lighting.hpp"

namespace tessera {
namespace {

// The blended triangles as one draw: every blended draw's vertices end to end, each triangle's
// corners in counter-clockwise-front order (a mirrored draw's are swapped), sorted far to near.
struct BlendGeometry {
    std::vector<glm::vec4> clip;
    std::vector<float> varyings;
    std::vector<std::uint32_t> indices;
    std::vector<std::uint32_t> draw_of;  // per sorted triangle (Fragment::primitive)
};

BlendGeometry gather(const FrameContext& frame, const std::vector<shaders::GBufferUniforms>& uniforms,
                     const std::vector<char>& blended, std::vector<TrivialArray<glm::vec4>>& clip, std::vector<TrivialArray<float>>& varyings,
                     Reservation& memory) {
    struct Triangle {
        float depth;  // view-space z of the centroid: more negative is farther
        std::uint32_t draw, corner[3];
    };
    // Every array at its final size, counted first (the sort's buffer is one more of triangles).
    std::size_t vertices = 0, varying_floats = 0, count = 0;
    for (std::size_t d = 0; d < blended.size(); ++d)
        if (blended[d]) {
            vertices += clip[d].size(), varying_floats += varyings[d].size();
            count += frame.scene.meshes[static_cast<std::size_t>(frame.scene.instances[d].mesh)].indices.size() / 3;
        }
    memory.add(vertices * sizeof(glm::vec4) + varying_floats * sizeof(float) + count * (2 * sizeof(Triangle) + 4 * sizeof(std::uint32_t)),
               "blended triangles, sorted (" + std::to_string(count) + ")");
    BlendGeometry g;
    g.clip.reserve(vertices), g.varyings.reserve(varying_floats), g.indices.reserve(3 * count), g.draw_of.reserve(count);
    std::vector<Triangle> triangles;
    triangles.reserve(count);
    for (std::size_t d = 0; d < blended.size(); ++d) {
        if (!blended[d]) continue;
        const MeshInstance& inst = frame.scene.instances[d];
        const Mesh& mesh = frame.scene.meshes[static_cast<std::size_t>(inst.mesh)];
        const auto base = static_cast<std::uint32_t>(g.clip.size());
        g.clip.insert(g.clip.end(), clip[d].begin(), clip[d].end());
        g.varyings.insert(g.varyings.end(), varyings[d].begin(), varyings[d].end());
        const bool mirrored = inst.mirrored();
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            glm::vec3 centroid(0.0f);
            for (int k = 0; k < 3; ++k) centroid += mesh.positions[mesh.indices[t + static_cast<std::size_t>(k)]];
            const float z = (uniforms[d].model_view * glm::vec4(centroid / 3.0f, 1.0f)).z;
            const std::uint32_t a = base + mesh.indices[t], b = base + mesh.indices[t + 1], c = base + mesh.indices[t + 2];
            triangles.push_back({z, static_cast<std::uint32_t>(d), {a, mirrored ? c : b, mirrored ? b : c}});
        }
    }
    // Far to near; equal depths keep the scene's order (stable), so the sort is deterministic.
    std::stable_sort(triangles.begin(), triangles.end(), [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });
    for (const Triangle& t : triangles) {
        g.indices.insert(g.indices.end(), t.corner, t.corner + 3);
        g.draw_of.push_back(t.draw);
    }
    return g;
}

// The tile loop's sink: single-sided back faces are culled here (the combined draw culls
// nothing, its draws differ), the rest shaded and blended over the lit pixel.
struct BlendSink {
    const std::vector<shaders::GBufferUniforms>& uniforms;
    const std::vector<std::uint32_t>& draw_of;
    const VaryingLayout& layout;
    const shaders::LightingUniforms& lighting;
    ImageRGB32F& target;

    bool tests_coverage(std::uint32_t) const { return true; }
    bool covers(const raster::Fragment& f) const { return f.front_facing || uniforms[draw_of[f.primitive]].double_sided; }
    void operator()(const raster::Fragment& f) const {
        const shaders::GBufferUniforms& u = uniforms[draw_of[f.primitive]];
        const shaders::GBufferFragmentOut<float> o = shaders::gbuffer_fragment<float>(layout.interpolate(f, u), u);
        const shaders::SurfaceInputs<float> in{o.view_position, o.view_normal, o.albedo.xyz(), o.emissive, o.occlusion,
                                               o.material.x, o.material.y};
        const glm::vec3 colour = shaders::lighting_fragment<float>(in, lighting, nullptr);
        const float alpha = std::clamp(o.albedo.w, 0.0f, 1.0f);
        glm::vec3& dst = target.at(f.x, f.y);
        dst = colour * alpha + dst * (1.0f - alpha);
    }
};

class BlendPass final : public Pass {
public:
    PassDesc describe(const FrameContext&) const override { return {"blend", {"lighting", "depth"}, {{"lighting", "rgb32f"}}, {}}; }
    std::string skip_reason(const FrameContext& frame) const override {
        return frame.scene.uses_alpha(AlphaMode::Blend) ? "" : "no material has alpha mode BLEND";
    }

    void run(FrameContext& frame, const std::set<std::string>&) override {
        const Scene& scene = frame.scene;
        const std::size_t draws = scene.instances.size();
        std::vector<char> blended(draws);
        std::vector<shaders::GBufferUniforms> uniforms;
        const shaders::BrdfModel brdf = frame_brdf(scene, frame.settings);
        for (std::size_t d = 0; d < draws; ++d) {
            blended[d] = scene.material_of(scene.meshes[static_cast<std::size_t>(scene.instances[d].mesh)]).alpha_mode == AlphaMode::Blend;
            uniforms.push_back(gbuffer_draw_uniforms(scene, frame.settings, frame.camera, scene.instances[d], brdf));
        }
        // Every varying the shaders read: the pass writes only the lit colour, which needs them all.
        VaryingLayout layout;
        layout.add(layout.position, 3, "view_position");
        layout.add(layout.normal, 3, "view_normal");
        if (scene.uses_textures()) layout.add(layout.uv, 2, "uv0");
        if (scene.uses_vertex_colors()) layout.add(layout.color0, 4, "color0");
        if (scene.uses_normal_maps()) layout.add(layout.tangent, 4, "tangent");
        Reservation memory(&frame.memory);  // (released after the arrays it counts)
        std::vector<TrivialArray<glm::vec4>> clip(draws);
        std::vector<TrivialArray<float>> varyings(draws);
        shade_vertices(frame, uniforms, layout, clip, varyings, memory, blended);
        const BlendGeometry g = gather(frame, uniforms, blended, clip, varyings, memory);

        const bool reversed = frame.camera.reversed_depth;
        raster::Rasterizer rasterizer({frame.settings.width, frame.settings.height, reversed}, frame.settings.tile, layout.count, frame.pool,
                                      &frame.memory);
        // GL_LEQUAL-like acceptance is not needed: a blended surface is never the depth buffer's own.
        rasterizer.set_depth_func(reversed ? raster::DepthFunc::Greater : raster::DepthFunc::Less);
        rasterizer.set_depth_write(false);
        rasterizer.draw(0, {g.clip, g.varyings, g.indices, raster::CullMode::None, {}, raster::FrontFace::CounterClockwise});
        const shaders::LightingUniforms lighting = lighting_uniforms(scene, frame.camera, frame.settings);
        rasterizer.execute(*frame.buffers.depth, BlendSink{uniforms, g.draw_of, layout, lighting, *frame.buffers.lighting});
        frame.report.shader_paths.emplace_back("blend", "scalar");
    }
};

}  // namespace

std::unique_ptr<Pass> make_blend_pass() { return std::make_unique<BlendPass>(); }

}  // namespace tessera
