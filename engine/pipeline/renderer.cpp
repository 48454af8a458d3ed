#include "pipeline/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "pipeline/frame_checks.hpp"
#include "pipeline/frame_graph.hpp"
#include "pipeline/pass_uniforms.hpp"
#include "pipeline/passes/passes.hpp"
#include "raster/setup.hpp"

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
    fc.view_d = cam.view();
    fc.view = glm::mat4(fc.view_d);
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
    add("occlusion", "r32f", b.occlusion);
    add("material", "rg32f", b.material);
    if (b.ssao_kernel) out.push_back({"ssao_kernel", "rgb32f", b.ssao_kernel->size() * sizeof(glm::vec3)});
    if (b.ssao_noise) out.push_back({"ssao_noise", "rgb32f", sizeof(shaders::NoiseTexture)});
    add("ssao_view_z", "r32f", b.ssao_view_z);
    add("ssao", "r32f", b.ssao);
    add("ssao_blur", "r32f", b.ssao_blur);
    add("lighting", "rgb32f", b.lighting);
    add("final", "rgba8_srgb", b.final);
    return out;
}

namespace {

// The outputs only some scenes have: what the scene would need for `name`, "" if it has it.
std::string scene_lacks(const Scene& scene, const RenderSettings& settings, const std::string& name) {
    if (name == "emissive" && !scene.uses_emission()) return "emissive material";
    if (name == "occlusion" && !scene.uses_occlusion()) return "material with an occlusion texture";
    if (name == "material" && frame_brdf(scene, settings) != shaders::BrdfModel::MetallicRoughness)
        return "material that is not a rough dielectric (or --brdf metallic-roughness)";
    return "";
}

std::uint64_t texel_bytes(const std::string& format) {
    if (format == "rgba32f") return 16;
    if (format == "rgb32f") return 12;
    if (format == "rg32f") return 8;
    return 4;  // r32f, rgba8_srgb
}

// What the frame holds whatever its size: the pass list, the report, each draw's uniforms and
// draw call, the pool's tasks (the tiles' scratch is reserved by the rasterizer). Measured by
// tests/memory (tens of KiB for the test scenes) and rounded well up.
constexpr std::uint64_t kBookkeepingBytes = 1u << 20;
constexpr std::uint64_t kPerDrawBytes = 2048;

// Reserves, before anything is allocated, the frame's buffers (every planned buffer at its
// format's size; the kernel and noise at theirs) and its bookkeeping. The passes reserve the
// rest (geometry, bins, temporaries) as they come to allocate it.
void reserve_buffers(const Scene& scene, const RenderSettings& s, const FramePlan& plan, MemoryLedger& memory) {
    const auto pixels = static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height);
    std::uint64_t bytes = kBookkeepingBytes + kPerDrawBytes * scene.instances.size();
    for (const auto& b : plan.buffers)
        bytes += b.name == "ssao_kernel" ? static_cast<std::uint64_t>(s.ssao.samples) * sizeof(glm::vec3)
                 : b.name == "ssao_noise" ? sizeof(shaders::NoiseTexture)
                                          : pixels * texel_bytes(b.format);
    // One reservation, so that a refusal names the whole of it.
    memory.reserve(bytes, "the " + std::to_string(plan.buffers.size()) + " buffers and the bookkeeping");
}

}  // namespace

FrameResult render_frame(const Scene& scene, const RenderSettings& settings) {
    validate(settings);
    ThreadPool pool(settings.threads);
    return render_frame(scene, settings, pool);
}

FrameResult render_frame(const Scene& scene, const RenderSettings& settings, ThreadPool& pool) {
    validate(settings);
    if (pool.thread_count() != settings.threads)
        throw std::invalid_argument("render_frame: a pool of " + std::to_string(pool.thread_count()) +
                                    " threads for settings.threads = " + std::to_string(settings.threads));
    FrameContext frame{scene, settings, resolve_camera(scene, settings), pool, {}, {}, {}, {}};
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
            if (!scene_lacks(scene, settings, name).empty()) continue;
            requested.push_back(name);
        }
    } else {
        for (const auto& name : requested)
            if (const std::string lacks = scene_lacks(scene, settings, name); !lacks.empty())
                throw InputError("--outputs " + name + ": " + scene.source + " has no " + lacks);
    }
    const auto passes = make_deferred_pipeline();
    const FramePlan plan = plan_frame(passes, frame, requested);
    std::uint64_t triangles = 0;
    for (const auto& inst : scene.instances) triangles += scene.meshes[static_cast<std::size_t>(inst.mesh)].indices.size() / 3;
    if (triangles > settings.max_triangles)
        throw InputError(scene.source + ": " + std::to_string(triangles) + " triangles exceed the limit of " +
                         std::to_string(settings.max_triangles) + " (--max-triangles)");
    frame.memory.set_budget(effective_memory_budget(settings), scene.source,
                            "--memory-budget; lower --width/--height or ask for fewer --outputs");
    reserve_buffers(scene, settings, plan, frame.memory);
    run_plan(plan, frame);
    frame.report.memory_estimate = frame.memory.peak();
    frame.report.memory_parts = frame.memory.entries();
    frame.report.buffers = allocated_buffers(frame.buffers);
    if (const auto failure = frame.check.finish(frame.buffers, scene, settings, &pool)) warn(failure->message);
    return {std::move(frame.buffers), std::move(frame.report)};
}

}  // namespace tessera
