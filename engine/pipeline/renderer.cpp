#include "pipeline/renderer.hpp"

#include <cmath>

#include "core/error.hpp"
#include "pipeline/frame_graph.hpp"
#include "pipeline/passes/passes.hpp"

namespace tessera {

FrameCamera resolve_camera(const Scene& scene, const RenderSettings& s) {
    Camera cam;
    if (s.camera >= 0) {
        if (s.camera >= static_cast<int>(scene.cameras.size()))
            throw InputError("--camera " + std::to_string(s.camera) + ": " + scene.source + " has " +
                             std::to_string(scene.cameras.size()) + " camera(s)");
        cam = scene.cameras[static_cast<std::size_t>(s.camera)];
    } else if (!scene.cameras.empty()) {
        cam = scene.cameras.front();
    } else {
        cam = default_camera(scene.world_bounds());
    }
    FrameCamera fc;
    fc.name = cam.name;
    fc.view = cam.view();
    fc.view_d = glm::inverse(glm::dmat4(cam.world));
    fc.reversed_depth = s.depth == DepthMode::Reversed;
    fc.projection = cam.projection(static_cast<float>(s.width) / static_cast<float>(s.height), fc.reversed_depth);
    fc.znear = cam.znear;
    fc.zfar = cam.zfar;
    return fc;
}

std::vector<BufferInfo> allocated_buffers(const FrameBuffers& b) {
    std::vector<BufferInfo> out;
    auto add = [&](const char* name, const char* format, const auto& image) {
        if (image) out.push_back({name, format, image->bytes()});
    };
    add("depth", "r32f", b.depth);
    add("position", "rgba32f", b.position);
    add("normal", "rgb32f", b.normal);
    add("albedo", "rgba8_srgb", b.albedo);
    add("emissive", "rgb32f", b.emissive);
    if (b.ssao_kernel) out.push_back({"ssao_kernel", "rgb32f", b.ssao_kernel->size() * sizeof(glm::vec3)});
    if (b.ssao_noise) out.push_back({"ssao_noise", "rgb32f", sizeof(shaders::NoiseTexture)});
    add("ssao", "r32f", b.ssao);
    add("ssao_blur", "r32f", b.ssao_blur);
    add("lighting", "rgb32f", b.lighting);
    add("final", "rgba8_srgb", b.final);
    return out;
}

FrameResult render_frame(const Scene& scene, const RenderSettings& settings) {
    validate(settings);
    ThreadPool pool(settings.threads);
    FrameContext frame{scene, settings, resolve_camera(scene, settings), pool, {}, {}};
    frame.report.threads = settings.threads;
    frame.report.tile = settings.tile;
    frame.report.width = settings.width;
    frame.report.height = settings.height;
    frame.report.scene = scene.source;
    frame.report.camera = frame.camera.name;
    frame.report.depth_mode = settings.depth == DepthMode::Reversed ? "reversed" : "standard";

    std::vector<std::string> requested = settings.outputs;
    if (requested.empty()) {
        for (const auto& name : all_output_names()) {
            if (!settings.ssao.enabled && (name == "ssao" || name == "ssao_blur")) continue;
            if (settings.blur == BlurMode::None && name == "ssao_blur") continue;
            requested.push_back(name);
        }
    }
    const auto passes = make_deferred_pipeline();
    const FramePlan plan = plan_frame(passes, frame, requested);
    run_plan(plan, frame);
    frame.report.buffers = allocated_buffers(frame.buffers);
    return {std::move(frame.buffers), std::move(frame.report)};
}

}  // namespace tessera
