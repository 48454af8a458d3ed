#include "cli/render_options.hpp"

#include <thread>

namespace tessera::cli {

void add_render_options(CLI::App* cmd, const std::shared_ptr<RenderOptions>& o) {
    o->settings.threads = std::max(1u, std::thread::hardware_concurrency());
    cmd->add_option("scene", o->scene, "a .gltf/.glb file, or 'cornell' for the built-in Cornell box")->required();
    cmd->add_option("--width", o->settings.width, "image width in pixels")->capture_default_str();
    cmd->add_option("--height", o->settings.height, "image height in pixels")->capture_default_str();
    cmd->add_option("--threads", o->settings.threads, "worker threads; 0 runs everything on the calling thread")
        ->capture_default_str();
    cmd->add_option("--tile", o->settings.tile, "tile edge in pixels")->capture_default_str();
    cmd->add_flag("--scalar-shaders", o->settings.scalar_shaders,
                  "run every shader one pixel at a time (its scalar instantiation: the same image, slower)");
    cmd->add_option("--lanes", o->settings.lanes,
                    "the lane width worker threads run the shaders on: auto (the widest), avx512x16, avx2x8 or sse2x4")
        ->capture_default_str();
    cmd->add_option("--camera", o->settings.camera, "camera index in traversal order (default: the first)");
    cmd->add_option("--ssao-method", o->method, "kernel: the lecture's SSAO; gtao: horizon-based (Jimenez 2016)")
        ->check(CLI::IsMember({"kernel", "gtao"}))
        ->capture_default_str();
    cmd->add_option("--ssao-samples", o->settings.ssao.samples, "SSAO kernel size (GTAO: depth taps)")->capture_default_str();
    cmd->add_option("--ssao-radius", o->settings.ssao.radius, "SSAO radius in scene units")->capture_default_str();
    cmd->add_option("--ssao-bias", o->settings.ssao.bias, "SSAO depth bias in scene units")->capture_default_str();
    cmd->add_option("--ssao-kernel", o->kernel,
                    "kernel: centre-biased hemisphere, unbiased hemisphere (random lengths only; 'uniform', its old name, still works), full sphere")
        ->check(CLI::IsMember({"biased", "unbiased", "uniform", "sphere"}))
        ->capture_default_str();
    cmd->add_option("--ssao-noise", o->noise, "per-pixel kernel rotation: the 4x4 noise texture, or none")
        ->check(CLI::IsMember({"4x4", "none"}))
        ->capture_default_str();
    cmd->add_option("--ssao-resolution", o->resolution, "AO at every pixel (full) or every other pixel (half)")
        ->check(CLI::IsMember({"full", "half"}))
        ->capture_default_str();
    cmd->add_option("--blur", o->blur, "AO blur: 4x4 box, depth-aware 4x4, or none")
        ->check(CLI::IsMember({"box4", "bilateral", "none"}))
        ->capture_default_str();
    cmd->add_option("--depth", o->depth, "depth buffer: standard (GL) or reversed (float reversed-Z)")
        ->check(CLI::IsMember({"standard", "reversed"}))
        ->capture_default_str();
    cmd->add_option("--ssao-center-offset", o->settings.ssao.center_offset,
                    "move P toward the camera by this fraction before sampling (grazing-angle fix)")
        ->capture_default_str();
    cmd->add_flag("--no-camera-relative", [o](std::int64_t) { o->settings.camera_relative = false; },
                  "compose model-view in float (shows the precision loss far from the origin)");
    cmd->add_flag("--no-ssao", o->no_ssao, "leave out SSAO and its blur (ambient is unoccluded)");
    cmd->add_option("--seed", o->settings.ssao.seed, "seed of the SSAO kernel and noise")->capture_default_str();
    cmd->add_option("--exposure", o->settings.exposure, "exposure multiplier before tone mapping")->capture_default_str();
    cmd->add_option("--ambient", o->settings.ambient, "ambient term k_a")->capture_default_str();
    cmd->add_option("--ao-apply", o->ao_apply,
                    "what the AO darkens: the ambient term, or all of the lighting (the lecture's last step)")
        ->check(CLI::IsMember({"ambient", "all"}))
        ->capture_default_str();
    cmd->add_flag("--no-cull", [o](std::int64_t) { o->settings.cull_back_faces = false; }, "draw back faces too");
    cmd->add_option_function<std::uint64_t>(
        "--memory-budget", [o](std::uint64_t mib) { o->settings.memory_budget = mib << 20; },
        "refuse frames estimated to need more MiB than this (default: 3/4 of RAM, at most 8192)");
    cmd->add_option("--max-triangles", o->settings.max_triangles, "refuse scenes with more triangles")->capture_default_str();
}

RenderSettings resolve_render_settings(RenderOptions& o) {
    RenderSettings& s = o.settings;
    s.ssao.enabled = !o.no_ssao;
    s.ssao.method = o.method == "gtao" ? AoMethod::Gtao : AoMethod::Kernel;
    s.ssao.kernel = o.kernel == "unbiased" || o.kernel == "uniform" ? shaders::KernelShape::Unbiased
                    : o.kernel == "sphere" ? shaders::KernelShape::Sphere
                                           : shaders::KernelShape::Biased;
    s.ssao.noise = o.noise != "none";
    s.ssao.half_resolution = o.resolution == "half";
    s.blur = o.blur == "none" ? BlurMode::None : (o.blur == "bilateral" ? BlurMode::Bilateral : BlurMode::Box4);
    s.depth = o.depth == "reversed" ? DepthMode::Reversed : DepthMode::Standard;
    s.ao_apply = o.ao_apply == "all" ? shaders::AoApply::All : shaders::AoApply::Ambient;
    validate(s);
    return s;
}

}  // namespace tessera::cli
