// tessera reference-ao and tessera pathtrace: the ray-traced references (Embree) that every
// approximation is measured against (docs/error-vs-runtime.md).
#include <chrono>
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "io/atomic_file.hpp"
#include "io/buffer_views.hpp"
#include "io/image_io.hpp"
#include "pipeline/renderer.hpp"
#include "reference/path_tracer.hpp"
#include "reference/reference_ao.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Checked before any work, so a bad --out fails at once, not after minutes of tracing.
void require_exr(const std::string& path) {
    const std::filesystem::path p(path);
    if (p.extension() != ".exr") throw InputError("--out " + path + ": must be an .exr file (float channels)");
    if (p.has_parent_path()) io::prepare_output_directory(p.parent_path());
}

struct ReferenceAoOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    int rays = 256;
    float radius = 0.0f;  // 0: the SSAO radius
    std::string weighting = "cosine";
    std::string occluders = "all";
    std::string out;
};

int run_reference_ao(ReferenceAoOptions& o) {
    require_exr(o.out);
    if (o.rays < 1 || o.rays > 1 << 20) throw InputError("--rays " + std::to_string(o.rays) + ": must be in [1, 1048576]");
    if (o.radius != 0.0f) o.render->settings.ssao.radius = o.radius;
    RenderSettings s = resolve_render_settings(*o.render);
    const Scene scene = load_scene(o.render->scene);
    s.ssao.enabled = false;
    s.outputs = {"position", "normal"};
    const FrameResult frame = render_frame(scene, s);
    ThreadPool pool(s.threads);
    const reference::RayScene rays(scene);
    const reference::ReferenceAoSettings ref{o.rays, s.ssao.radius,
                                             o.weighting == "uniform" ? reference::AoWeighting::Uniform : reference::AoWeighting::Cosine,
                                             s.ssao.seed};
    const auto t0 = Clock::now();
    const reference::AoImage ao =
        reference::reference_ao(rays, *frame.buffers.position, *frame.buffers.normal, resolve_camera(scene, s), ref, pool,
                                o.occluders == "visible" ? reference::AoOccluders::Visible : reference::AoOccluders::All);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    io::write_exr(o.out, ao.width(), ao.height(), 2, &ao.data()->x, {"ao", "ao_stderr"});
    double sum = 0.0, se = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < ao.height(); ++y)
        for (int x = 0; x < ao.width(); ++x)
            if (frame.buffers.position->at(x, y).w != 0.0f) sum += ao.at(x, y).x, se += ao.at(x, y).y, ++n;
    std::printf("reference-ao: %s, %dx%d, %s weighting, %s occluders, %d rays/pixel, radius %g: %zu covered pixels, mean AO %.4f, "
                "mean standard error %.4f, %.0f ms\nwrote %s (channels ao, ao_stderr)\n",
                scene.source.c_str(), s.width, s.height, o.weighting.c_str(), o.occluders.c_str(), o.rays, s.ssao.radius, n,
                n ? sum / static_cast<double>(n) : 1.0, n ? se / static_cast<double>(n) : 0.0, ms, o.out.c_str());
    return 0;
}

struct PathTraceOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    reference::PathTraceSettings pt;
    std::string lights = "auto";
    std::string out;
};

int run_pathtrace(PathTraceOptions& o) {
    require_exr(o.out);
    if (o.pt.spp < 1 || o.pt.spp > 1 << 20) throw InputError("--spp " + std::to_string(o.pt.spp) + ": must be in [1, 1048576]");
    if (o.pt.max_depth < 1 || o.pt.max_depth > 1024) throw InputError("--max-depth: must be in [1, 1024]");
    if (!(o.pt.environment >= 0.0f) || !std::isfinite(o.pt.environment)) throw InputError("--environment: must be a finite number >= 0");
    o.pt.lights = o.lights == "area" ? reference::PathLights::Area
                  : o.lights == "punctual" ? reference::PathLights::Punctual
                                           : reference::PathLights::Auto;
    RenderSettings s = resolve_render_settings(*o.render);
    s.depth = DepthMode::Standard;
    const Scene scene = load_scene(o.render->scene);
    ThreadPool pool(s.threads);
    const reference::RayScene rays(scene);
    const auto t0 = Clock::now();
    const ImageRGB32F img = reference::path_trace(rays, resolve_camera(scene, s), s.width, s.height, o.pt, pool);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    io::write_exr(o.out, img);
    // A tone-mapped picture beside it, through the same composite stage as `tessera render`.
    std::filesystem::path png(o.out);
    png.replace_extension(".png");
    io::write_png(png, io::tone_mapped(img, s.exposure));
    std::printf("pathtrace: %s, %dx%d, %d spp, %.0f ms\nwrote %s and %s\n", scene.source.c_str(), s.width, s.height, o.pt.spp, ms,
                o.out.c_str(), png.string().c_str());
    return 0;
}

}  // namespace

Command add_reference_ao_command(CLI::App& app) {
    auto o = std::make_shared<ReferenceAoOptions>();
    CLI::App* cmd = app.add_subcommand("reference-ao", "Ray-traced ground-truth AO (Embree) at the G-buffer's surface points");
    add_render_options(cmd, o->render);
    cmd->add_option("--rays", o->rays, "rays per pixel")->capture_default_str();
    cmd->add_option("--radius", o->radius, "occlusion radius in scene units (default: --ssao-radius)");
    cmd->add_option("--weighting", o->weighting, "cosine: ambient occlusion; uniform: obscurance (docs/error-vs-runtime.md)")
        ->check(CLI::IsMember({"cosine", "uniform"}))
        ->capture_default_str();
    cmd->add_option("--occluders", o->occluders,
                    "all: the whole scene (the ground truth); visible: only surfaces the camera sees in the image, "
                    "what a depth buffer can hold (docs/error-vs-runtime.md)")
        ->check(CLI::IsMember({"all", "visible"}))
        ->capture_default_str();
    cmd->add_option("--out", o->out, "output .exr: channel ao in [0, 1], channel ao_stderr its standard error")->required();
    return [o] { return run_reference_ao(*o); };
}

Command add_pathtrace_command(CLI::App& app) {
    auto o = std::make_shared<PathTraceOptions>();
    CLI::App* cmd = app.add_subcommand("pathtrace", "Path-traced reference image of a diffuse scene (Embree)");
    add_render_options(cmd, o->render);
    cmd->add_option("--spp", o->pt.spp, "paths per pixel")->capture_default_str();
    cmd->add_option("--max-depth", o->pt.max_depth, "most bounces per path")->capture_default_str();
    cmd->add_option("--lights", o->lights, "area: emissive triangles; punctual: the deferred pipeline's lights; auto: area if any")
        ->check(CLI::IsMember({"auto", "area", "punctual"}))
        ->capture_default_str();
    cmd->add_option("--environment", o->pt.environment, "radiance of a uniform sky seen by bounce rays (use --ambient's value to match the deferred ambient)")
        ->capture_default_str();
    cmd->add_option("--path-seed", o->pt.seed, "seed of the path sampler")->capture_default_str();
    cmd->add_option("--out", o->out, "output .exr (linear radiance); a tone-mapped .png is written beside it")->required();
    return [o] { return run_pathtrace(*o); };
}

}  // namespace tessera::cli
