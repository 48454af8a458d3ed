#include "debug/fragment_history.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "pipeline/pass_uniforms.hpp"
#include "raster/clipper.hpp"
#include "raster/coverage_rules.hpp"
#include "raster/fixed_point.hpp"
#include "raster/setup.hpp"

namespace tessera::debug {
namespace {

// Tests one clip-space triangle (already inside the clip volume) against the pixel centre with
// the engine's own setup (snapping, winding) and the coverage rules of coverage_rules.hpp.
bool test_triangle(const glm::vec4 clip[3], const raster::Viewport& vp, raster::FrontFace facing, int x, int y, FragmentRecord& rec,
                   bool& front) {
    raster::SetupTriangle t;
    int order[3];
    const raster::SetupResult r = raster::setup_triangle(clip[0], clip[1], clip[2], vp, raster::CullMode::None, facing, t, order);
    if (r != raster::SetupResult::Ok) return false;
    const raster::Fixed2 sample{raster::kSubpixelScale * x + raster::kHalfPixel, raster::kSubpixelScale * y + raster::kHalfPixel};
    const raster::Fixed2 v0{t.x[0], t.y[0]}, v1{t.x[1], t.y[1]}, v2{t.x[2], t.y[2]};
    const raster::Coverage c = raster::classify_coverage(v0, v1, v2, sample);
    if (c == raster::Coverage::Outside || c == raster::Coverage::Degenerate) return false;
    // Screen-space barycentrics from the edge functions, then perspective-correct with 1/w.
    double e[3], w[3], sum = 0.0;
    for (int i = 0; i < 3; ++i) e[i] = static_cast<double>(raster::edge_value(t, i, sample.x, sample.y)) / static_cast<double>(t.area);
    rec.depth = static_cast<float>(e[0] * t.z[0] + e[1] * t.z[1] + e[2] * t.z[2]);
    for (int i = 0; i < 3; ++i) sum += w[i] = e[i] * t.inv_w[i];
    for (int i = 0; i < 3; ++i) rec.barycentrics[order[i]] = static_cast<float>(w[i] / sum);
    front = t.front_facing;
    rec.front_facing = t.front_facing;
    if (c == raster::Coverage::FillRuleTie) {
        rec.outcome = "fill-rule tie";
        rec.detail = "the pixel centre is exactly on an edge that is neither top nor left: the neighbour sharing it owns the pixel";
    }
    return true;
}

}  // namespace

std::vector<FragmentRecord> fragment_history(const Scene& scene, const RenderSettings& s, const FrameCamera& cam, int x, int y,
                                             float final_depth) {
    std::vector<FragmentRecord> out;
    const raster::Viewport vp{s.width, s.height, cam.reversed_depth};
    const raster::ClipPlanes planes{static_cast<float>(2.0 * raster::kGuardBandHalfExtent / s.width),
                                    static_cast<float>(2.0 * raster::kGuardBandHalfExtent / s.height), cam.reversed_depth};
    raster::ClipScratch scratch;
    const shaders::BrdfModel brdf = frame_brdf(scene, s);
    for (std::size_t ii = 0; ii < scene.instances.size(); ++ii) {
        const MeshInstance& inst = scene.instances[ii];
        const Mesh& mesh = scene.meshes[static_cast<std::size_t>(inst.mesh)];
        // The frame's own vertex shader and uniforms, so the clip positions are the frame's to
        // the bit and the owner named here is the owner the frame drew.
        const shaders::GBufferUniforms u = gbuffer_draw_uniforms(scene, s, cam, inst, brdf);
        const bool double_sided = scene.material_of(mesh).double_sided;
        const raster::FrontFace facing = raster::front_face_of(inst.mirrored());
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            glm::vec4 clip[3];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.indices[t + static_cast<std::size_t>(k)];
                clip[k] = shaders::gbuffer_vertex({mesh.positions[v], mesh.normals[v], mesh.uv0.empty() ? glm::vec2(0.0f) : mesh.uv0[v]}, u).clip_position;
            }
            const raster::ClipResult cr = raster::classify(clip[0], clip[1], clip[2], planes);
            if (cr == raster::ClipResult::Outside) continue;
            // A triangle that crosses a clip plane is tested piece by piece, as the rasterizer
            // draws it: the polygon left after clipping, as a fan.
            std::vector<std::array<glm::vec4, 3>> pieces;
            if (cr == raster::ClipResult::Inside) {
                pieces.push_back({clip[0], clip[1], clip[2]});
            } else {
                scratch.in.clear();
                scratch.varyings.clear();
                for (const glm::vec4& c : clip) scratch.in.push_back({c, 0});
                raster::clip_polygon(scratch, 0, planes);
                for (std::size_t k = 1; k + 1 < scratch.in.size(); ++k)
                    pieces.push_back({scratch.in[0].clip, scratch.in[k].clip, scratch.in[k + 1].clip});
            }
            for (const auto& piece : pieces) {
                FragmentRecord rec;
                bool front = true;
                if (!test_triangle(piece.data(), vp, facing, x, y, rec, front)) continue;
                rec.mesh = mesh.name.empty() ? "mesh " + std::to_string(inst.mesh) : mesh.name;
                rec.instance = static_cast<std::uint32_t>(ii);
                rec.triangle = static_cast<std::uint32_t>(t / 3);
                rec.clipped = cr == raster::ClipResult::Clipped;
                if (rec.clipped) {
                    // Barycentrics of a clipped piece are relative to the piece, not the triangle.
                    rec.detail = "crossed a clip plane; the part left after clipping covers the pixel";
                }
                if (rec.outcome.empty() && s.cull_back_faces && !front && !double_sided) {
                    rec.outcome = "culled";
                    rec.detail = std::string("a back face (") +
                                 (facing == raster::FrontFace::Clockwise ? "counter-clockwise on screen: the instance is mirrored" : "clockwise on screen") +
                                 "), and back faces are culled (--no-cull draws them)";
                }
                out.push_back(rec);
                break;
            }
        }
    }
    // The depth test: the nearest surviving fragment wrote the G-buffer (GL_LESS keeps the first
    // of equal depths, in draw order; reversed depth keeps the largest).
    int winner = -1;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!out[i].outcome.empty()) continue;
        const bool nearer = winner < 0 || (cam.reversed_depth ? out[i].depth > out[static_cast<std::size_t>(winner)].depth
                                                              : out[i].depth < out[static_cast<std::size_t>(winner)].depth);
        if (nearer) winner = static_cast<int>(i);
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!out[i].outcome.empty()) continue;
        if (static_cast<int>(i) == winner) {
            out[i].outcome = "passed";
            char buf[160];
            std::snprintf(buf, sizeof buf, "nearest: wrote the G-buffer (depth buffer holds %.9g)", final_depth);
            if (out[i].detail.empty()) out[i].detail = buf;
            else out[i].detail += std::string("; ") + buf;
        } else {
            out[i].outcome = "depth";
            char buf[160];
            std::snprintf(buf, sizeof buf, "behind the nearest fragment (depth %.9g vs %.9g)", out[i].depth,
                          out[static_cast<std::size_t>(winner)].depth);
            out[i].detail = buf;
        }
    }
    return out;
}

}  // namespace tessera::debug
