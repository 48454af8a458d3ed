#pragma once
// The frames the graders feed the student's stage: rendered by the reference solution when the
// expected files are written (scripts/lab.sh expected), read back from them when grading.
#include <cmath>
#include <stdexcept>

#include "grader.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/renderer.hpp"
#include "raster/rasterizer.hpp"
#include "scene/cornell.hpp"
#include "shaders_cpp/gbuffer.hpp"

namespace tessera::lab {

inline RenderSettings cornell_settings() {
    RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.threads = 2;
    return s;
}

// The Cornell box's G-buffer (position, normal, albedo) at 96x72. Graders call it only inside
// an input's `make` (lazily): rendering runs every lab's file, and a grader must not.
inline FrameResult cornell_gbuffer() {
    RenderSettings s = cornell_settings();
    s.ssao.enabled = false;
    s.outputs = {"position", "normal", "albedo"};
    return render_frame(make_cornell_box(), s);
}

// The reference rasterization of the Cornell box at cornell_settings(), for lab 1's grader: per
// pixel, channel 0 the instance + 1 (0: nothing drawn), 1-3 the mesh vertices at the triangle's
// three set-up corners, 4-6 the fragment's perspective-correct weights for those corners, 7 1
// if front facing. Made by the engine's rasterizer with the reference's rules and vertex
// shader when the expected files are written; a grader reads it back, so grading lab 1 never
// runs lab 6's file. (Each vertex's index rides along as a varying, so the corners come out in
// set-up order; a clipped triangle would give fractional indices, and is refused.)
inline FloatImage cornell_fragments() {
    const Scene scene = make_cornell_box();
    const RenderSettings s = cornell_settings();
    const FrameCamera cam = resolve_camera(scene, s);
    ThreadPool pool(0);
    raster::Rasterizer r({s.width, s.height, cam.reversed_depth}, s.tile, 1, pool);
    r.set_depth_func(cam.reversed_depth ? raster::DepthFunc::Greater : raster::DepthFunc::Less);
    std::vector<std::vector<glm::vec4>> clip(scene.instances.size());
    std::vector<std::vector<float>> ids(scene.instances.size());
    std::vector<raster::DrawCall> calls;
    const shaders::BrdfModel brdf = frame_brdf(scene, s);
    for (std::size_t d = 0; d < scene.instances.size(); ++d) {
        const MeshInstance& inst = scene.instances[d];
        const Mesh& mesh = scene.meshes[static_cast<std::size_t>(inst.mesh)];
        const shaders::GBufferUniforms u = gbuffer_draw_uniforms(scene, s, cam, inst, brdf);
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            clip[d].push_back(shaders::gbuffer_vertex({mesh.positions[i], mesh.normals[i], glm::vec2(0.0f)}, u).clip_position);
            ids[d].push_back(static_cast<float>(i));
        }
        const bool cull = s.cull_back_faces && !scene.material_of(mesh).double_sided;
        calls.push_back({static_cast<std::uint32_t>(d), {clip[d], ids[d], mesh.indices, cull ? raster::CullMode::Back : raster::CullMode::None}});
    }
    r.draw_all(calls);
    FloatImage out{s.width, s.height, 8, std::vector<float>(static_cast<std::size_t>(s.width * s.height * 8), 0.0f)};
    ImageR32F depth(s.width, s.height);
    r.execute_visible(depth, cam.reversed_depth ? 0.0f : 1.0f, [](int, int, int) {}, [&](const raster::Fragment& f) {
        float* p = &out.data[(static_cast<std::size_t>(f.y) * static_cast<std::size_t>(s.width) + static_cast<std::size_t>(f.x)) * 8];
        p[0] = static_cast<float>(f.draw + 1);
        for (int k = 0; k < 3; ++k) {
            p[1 + k] = f.corners[k];
            if (f.corners[k] != std::floor(f.corners[k])) throw std::runtime_error("cornell_fragments: a clipped triangle");
            p[4 + k] = f.barycentric[k];
        }
        p[7] = f.front_facing ? 1.0f : 0.0f;
    });
    return out;
}

inline FloatImage albedo_image(const ImageRGBA8& albedo) {
    ImageRGBA32F out(albedo.width(), albedo.height());
    for (int y = 0; y < albedo.height(); ++y)
        for (int x = 0; x < albedo.width(); ++x) out.at(x, y) = glm::vec4(albedo.at(x, y)) / 255.0f;
    return to_float_image(out);
}

}  // namespace tessera::lab
