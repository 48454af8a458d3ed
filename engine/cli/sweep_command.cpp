// tessera sweep SCENE --out DIR: every SSAO configuration's error against the ray-traced
// ground truth, next to its run time (docs/error-vs-runtime.md).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include <unistd.h>

#include "analysis/filter_sweep.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

struct SweepOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    analysis::SweepSettings sweep;
    std::vector<int> samples = {4, 8, 16, 32, 64, 128, 256};
    std::string weighting = "cosine";
    bool no_whole_image = false;
    std::string out = "out/sweep";
};

// A progress bar with an ETA on stderr (a line per step when stderr is not a terminal).
class ProgressBar {
public:
    void operator()(const std::string& what, int done, int total) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
        const int width = 30, filled = total > 0 ? width * done / total : width;
        const bool tty = ::isatty(2) != 0;
        std::fprintf(stderr, "%s[%s%s] %d/%d  ETA %d:%02d  %s%s", tty ? "\r\033[K" : "", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                     std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total, static_cast<int>(eta) / 60,
                     static_cast<int>(eta) % 60, what.c_str(), tty && done < total ? "" : "\n");
        std::fflush(stderr);
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

int run_sweep(SweepOptions& o) {
    analysis::SweepSettings& s = o.sweep;
    s.base = resolve_render_settings(*o.render);
    s.base.depth = DepthMode::Standard;
    for (int n : o.samples)
        if (n < 1 || n > 1024) throw InputError("--samples " + std::to_string(n) + ": must be in [1, 1024]");
    if (s.reference_rays < 1) throw InputError("--reference-rays: must be >= 1");
    if (s.runs < 1 || s.runs > 1000) throw InputError("--runs: must be in [1, 1000]");
    if (s.converged_samples < 1 || s.converged_samples > 1024) throw InputError("--converged-samples: must be in [1, 1024]");
    for (int n : s.path_spp)
        if (n < 1) throw InputError("--path-spp: every count must be >= 1");
    if (s.path_reference_spp < 1) throw InputError("--path-reference-spp: must be >= 1");
    s.weighting = o.weighting == "uniform" ? reference::AoWeighting::Uniform : reference::AoWeighting::Cosine;
    s.whole_image = !o.no_whole_image && s.base.ssao.enabled;
    s.configs = analysis::standard_configs(o.samples);
    const Scene scene = load_scene(o.render->scene);
    ProgressBar bar;
    const analysis::SweepResult result = analysis::run_sweep(scene, s, std::ref(bar));
    const auto written = analysis::write_sweep(o.out, result, s);
    std::printf("sweep: %s, %dx%d, %zu configurations\n", scene.source.c_str(), s.base.width, s.base.height, result.rows.size());
    std::vector<const analysis::SweepRow*> front;
    for (const auto& row : result.rows)
        if (row.pareto) front.push_back(&row);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->time.median_ms < b->time.median_ms; });
    for (const analysis::SweepRow* row : front)
        std::printf("  Pareto: %-48s %8.2f ms  RMSE %.4f\n", row->config.name().c_str(), row->time.median_ms, row->all.rmse);
    std::printf("%s", analysis::describe_fronts(result).c_str());
    std::printf("wrote %zu files to %s/\n", written.size(), o.out.c_str());
    return 0;
}

struct FilterSweepOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    analysis::FilterSweepSettings sweep;
    std::string out = "out/filters";
};

int run_filter_sweep(FilterSweepOptions& o) {
    analysis::FilterSweepSettings& s = o.sweep;
    s.base = resolve_render_settings(*o.render);
    if (s.rays_per_axis < 1 || s.rays_per_axis > 64) throw InputError("--rays-per-axis: must be in [1, 64]");
    if (s.runs < 1 || s.runs > 1000) throw InputError("--runs: must be in [1, 1000]");
    const Scene scene = load_scene(o.render->scene);
    if (!scene.uses_textures()) throw InputError(scene.source + ": no textured material with TEXCOORD_0: nothing to filter");
    ProgressBar bar;
    const analysis::FilterSweepResult result = analysis::run_filter_sweep(scene, s, std::ref(bar));
    const auto written = analysis::write_filter_sweep(o.out, result, s);
    std::printf("filter-sweep: %s, %dx%d, truth %d rays/pixel\n", scene.source.c_str(), s.base.width, s.base.height,
                s.rays_per_axis * s.rays_per_axis);
    for (const analysis::FilterRow& row : result.rows)
        std::printf("  %-28s %8.2f ms  RMSE %.4f%s\n", row.config.name().c_str(), row.time.median_ms, row.error.rmse,
                    row.pareto ? "  (Pareto)" : "");
    std::printf("wrote %zu files to %s/\n", written.size(), o.out.c_str());
    return 0;
}

}  // namespace

Command add_filter_sweep_command(CLI::App& app) {
    auto o = std::make_shared<FilterSweepOptions>();
    CLI::App* cmd = app.add_subcommand("filter-sweep", "Error of every texture filter against a supersampled albedo, next to its run time");
    add_render_options(cmd, o->render);
    cmd->add_option("--out", o->out, "output directory")->capture_default_str();
    cmd->add_option("--rays-per-axis", o->sweep.rays_per_axis, "the truth's rays per pixel, per axis (16: 256 rays)")->capture_default_str();
    cmd->add_option("--runs", o->sweep.runs, "timed runs per filter (median reported)")->capture_default_str();
    return [o] { return run_filter_sweep(*o); };
}

Command add_sweep_command(CLI::App& app) {
    auto o = std::make_shared<SweepOptions>();
    CLI::App* cmd = app.add_subcommand("sweep", "Error of every SSAO configuration against ray-traced AO, next to its run time");
    add_render_options(cmd, o->render);
    cmd->add_option("--out", o->out, "output directory")->capture_default_str();
    cmd->add_option("--samples", o->samples, "comma-separated sample counts")->delimiter(',')->capture_default_str();
    cmd->add_option("--reference-rays", o->sweep.reference_rays, "rays per pixel of the ground truth")->capture_default_str();
    cmd->add_option("--weighting", o->weighting, "ground truth: cosine (AO) or uniform (obscurance)")
        ->check(CLI::IsMember({"cosine", "uniform"}))
        ->capture_default_str();
    cmd->add_option("--runs", o->sweep.runs, "timed runs per configuration (median reported)")->capture_default_str();
    cmd->add_option("--converged-samples", o->sweep.converged_samples, "samples of each configuration's converged estimator")
        ->capture_default_str();
    cmd->add_option("--path-spp", o->sweep.path_spp, "path tracer sample counts for its error-vs-time curve")->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--path-reference-spp", o->sweep.path_reference_spp, "samples of the path-traced reference")->capture_default_str();
    cmd->add_flag("--no-whole-image", o->no_whole_image, "skip the deferred-vs-path-traced comparison");
    return [o] { return run_sweep(*o); };
}

}  // namespace tessera::cli
