// tessera render SCENE [options]: one frame through every stage, each stage's image written.
#include <cstdio>
#include <thread>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "io/frame_writer.hpp"
#include "pipeline/renderer.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

struct RenderOptions {
    std::string scene;
    std::string out = "out";
    RenderSettings settings;
    std::string kernel = "biased";
    std::string blur = "box4";
    std::string depth = "standard";
    bool no_ssao = false;
    std::vector<std::string> outputs;
    bool quiet = false;
    std::string break_pixel;
};

// "X,Y" or "X,Y:STAGE".
void parse_break_pixel(const std::string& text, RenderSettings& s) {
    const auto colon = text.find(':');
    const std::string xy = text.substr(0, colon);
    const auto comma = xy.find(',');
    try {
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        s.break_x = std::stoi(xy.substr(0, comma));
        s.break_y = std::stoi(xy.substr(comma + 1));
    } catch (const std::exception&) {
        throw InputError("--break-pixel '" + text + "': expected X,Y or X,Y:STAGE");
    }
    if (s.break_x < 0) throw InputError("--break-pixel '" + text + "': X and Y must be >= 0");
    if (colon != std::string::npos) s.break_stage = text.substr(colon + 1);
}

int run_render(RenderOptions& o) {
    RenderSettings& s = o.settings;
    s.ssao.enabled = !o.no_ssao;
    s.ssao.kernel = o.kernel == "uniform" ? shaders::KernelShape::Uniform : shaders::KernelShape::Biased;
    s.blur = o.blur == "none" ? BlurMode::None : (o.blur == "bilateral" ? BlurMode::Bilateral : BlurMode::Box4);
    s.depth = o.depth == "reversed" ? DepthMode::Reversed : DepthMode::Standard;
    for (const auto& item : o.outputs)
        if (!item.empty()) s.outputs.push_back(item);
    if (!o.break_pixel.empty()) parse_break_pixel(o.break_pixel, s);
    validate(s);
    const Scene scene = load_scene(o.scene);
    const FrameResult frame = render_frame(scene, s);
    const auto written = io::write_frame(o.out, frame);
    if (o.quiet) return 0;
    double total = 0.0;
    std::printf("tessera: %s, %dx%d, %u thread(s), %dx%d tiles, camera '%s'\n", scene.source.c_str(), s.width, s.height,
                s.threads, s.tile, s.tile, frame.report.camera.c_str());
    for (const auto& p : frame.report.passes) {
        std::printf("  %-12s %9.2f ms\n", p.name.c_str(), p.ms);
        total += p.ms;
    }
    std::printf("  %-12s %9.2f ms\n", "frame", total);
    for (const auto& sk : frame.report.skipped) std::printf("  %-12s skipped (%s)\n", sk.name.c_str(), sk.reason.c_str());
    const auto& t = frame.report.triangles;
    std::printf("  triangles: %llu submitted, %llu culled, %llu clipped, %llu binned\n",
                static_cast<unsigned long long>(t.submitted), static_cast<unsigned long long>(t.culled),
                static_cast<unsigned long long>(t.clipped), static_cast<unsigned long long>(t.binned));
    std::printf("wrote %zu files to %s/:\n", written.size(), o.out.c_str());
    for (const auto& p : written) std::printf("  %s\n", p.string().c_str());
    return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    o->settings.threads = std::max(1u, std::thread::hardware_concurrency());
    CLI::App* cmd = app.add_subcommand("render", "Render SCENE through G-buffer, SSAO, blur, lighting and composite");
    cmd->add_option("scene", o->scene, "a .gltf/.glb file, or 'cornell' for the built-in Cornell box")->required();
    cmd->add_option("--out", o->out, "output directory")->capture_default_str();
    cmd->add_option("--width", o->settings.width, "image width in pixels")->capture_default_str();
    cmd->add_option("--height", o->settings.height, "image height in pixels")->capture_default_str();
    cmd->add_option("--threads", o->settings.threads, "worker threads; 0 runs everything on the calling thread")
        ->capture_default_str();
    cmd->add_option("--tile", o->settings.tile, "tile edge in pixels")->capture_default_str();
    cmd->add_option("--camera", o->settings.camera, "camera index in traversal order (default: the first)");
    cmd->add_option("--ssao-samples", o->settings.ssao.samples, "SSAO kernel size")->capture_default_str();
    cmd->add_option("--ssao-radius", o->settings.ssao.radius, "SSAO radius in scene units")->capture_default_str();
    cmd->add_option("--ssao-bias", o->settings.ssao.bias, "SSAO depth bias in scene units")->capture_default_str();
    cmd->add_option("--ssao-kernel", o->kernel, "kernel shape")->check(CLI::IsMember({"biased", "uniform"}))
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
    cmd->add_option("--outputs", o->outputs, "comma-separated outputs: depth,position,normal,albedo,ssao,ssao_blur,lighting,final")
        ->delimiter(',');
    cmd->add_option("--seed", o->settings.ssao.seed, "seed of the SSAO kernel and noise")->capture_default_str();
    cmd->add_option("--exposure", o->settings.exposure, "exposure multiplier before tone mapping")->capture_default_str();
    cmd->add_option("--ambient", o->settings.ambient, "ambient term k_a")->capture_default_str();
    cmd->add_flag("--no-cull", [o](std::int64_t) { o->settings.cull_back_faces = false; }, "draw back faces too");
    cmd->add_option_function<std::uint64_t>(
        "--memory-budget", [o](std::uint64_t mib) { o->settings.memory_budget = mib << 20; },
        "refuse frames estimated to need more MiB than this (default: 3/4 of RAM, at most 8192)");
    cmd->add_option("--max-triangles", o->settings.max_triangles, "refuse scenes with more triangles")->capture_default_str();
    cmd->add_option("--break-pixel", o->break_pixel,
                    "X,Y[:STAGE]: call tessera_debug_break() before that pixel's shader (STAGE: gbuffer, ssao, blur, lighting, composite)");
    cmd->add_flag("--quiet", o->quiet, "print nothing on success");
    return [o] { return run_render(*o); };
}

}  // namespace tessera::cli
