// tessera bench SCENE: per-pass timings over many frames (docs/performance.md). The JSON
// names are read by other tools: passes[].name/median_ms/min_ms/max_ms, frame, triangles_per_s,
// peak_rss_bytes (and, added here, peak_private_bytes and buffer_bytes).
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/pass_timing.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "pipeline/renderer.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

struct BenchOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    int frames = 10;
    int warmup = 3;
    bool json = false;
};

// The process's private memory now: /proc/self/status's RssAnon (Linux), 0 where unknown.
// Unlike the resident set it leaves out the shared libraries' file pages (81 MiB of
// OpenImageIO and its plugins' libraries here), which do not depend on the frame.
std::uint64_t private_bytes_now() {
    std::ifstream status("/proc/self/status");
    std::string key;
    std::uint64_t kib = 0;
    while (status >> key) {
        if (key == "RssAnon:") {
            status >> kib;
            return kib * 1024u;
        }
        status.ignore(1 << 12, '\n');
    }
    return 0;
}

int run_bench(BenchOptions& o) {
    if (o.frames < 1 || o.frames > 100000) throw InputError("--frames: must be in [1, 100000]");
    if (o.warmup < 0 || o.warmup > 100000) throw InputError("--warmup: must be in [0, 100000]");
    const RenderSettings s = resolve_render_settings(*o.render);
    const Scene scene = load_scene(o.render->scene);
    std::uint64_t peak_private = 0, buffer_bytes = 0;
    ThreadPool pool(s.threads);  // one pool for every frame, as a live application keeps one
    analysis::PassTimes times = analysis::time_passes(scene, s, pool, o.frames, o.warmup, [&](const FrameResult& f) {
        peak_private = std::max(peak_private, private_bytes_now());  // while the frame's buffers are alive
        buffer_bytes = 0;
        for (const BufferInfo& b : f.report.buffers) buffer_bytes += b.bytes;
    });
    const std::vector<std::string>& order = times.stages;
    std::map<std::string, std::vector<double>>& per_stage = times.ms;
    const std::vector<double>& frame_ms = times.frame_ms;
    const std::uint64_t triangles = times.triangles;
    struct rusage usage {};
    ::getrusage(RUSAGE_SELF, &usage);
    const auto peak = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports KiB
    const analysis::TimeStats frame = analysis::time_stats(frame_ms);
    const analysis::TimeStats geometry = analysis::time_stats(per_stage["gbuffer"]);
    const double tris_per_s = geometry.median_ms > 0.0 ? static_cast<double>(triangles) / (geometry.median_ms * 1e-3) : 0.0;
    if (o.json) {
        nlohmann::ordered_json j;
        j["scene"] = scene.source;
        j["width"] = s.width;
        j["height"] = s.height;
        j["threads"] = s.threads;
        j["frames"] = o.frames;
        j["warmup"] = o.warmup;
        j["passes"] = nlohmann::ordered_json::array();
        for (const std::string& stage : order) {
            const analysis::TimeStats t = analysis::time_stats(per_stage[stage]);
            j["passes"].push_back({{"name", stage}, {"median_ms", t.median_ms}, {"min_ms", t.min_ms}, {"max_ms", t.max_ms}});
        }
        j["frame"] = {{"median_ms", frame.median_ms}, {"min_ms", frame.min_ms}, {"max_ms", frame.max_ms}};
        j["triangles"] = triangles;
        j["triangles_per_s"] = tris_per_s;
        j["peak_rss_bytes"] = peak;
        j["peak_private_bytes"] = peak_private;
        j["buffer_bytes"] = buffer_bytes;
        std::puts(j.dump(2).c_str());
        return 0;
    }
    std::printf("bench: %s, %dx%d, %u thread(s), %d frames after %d warm-up\n", scene.source.c_str(), s.width, s.height, s.threads,
                o.frames, o.warmup);
    std::printf("  %-10s %10s %10s %10s\n", "pass", "median ms", "min ms", "max ms");
    for (const std::string& stage : order) {
        const analysis::TimeStats t = analysis::time_stats(per_stage[stage]);
        std::printf("  %-10s %10.2f %10.2f %10.2f\n", stage.c_str(), t.median_ms, t.min_ms, t.max_ms);
    }
    std::printf("  %-10s %10.2f %10.2f %10.2f\n", "frame", frame.median_ms, frame.min_ms, frame.max_ms);
    constexpr double kMiB = 1 << 20;
    std::printf("  %.3g triangles/s in the G-buffer pass; peak resident memory %.1f MiB (private %.1f MiB), frame buffers %.1f MiB\n",
                tris_per_s, static_cast<double>(peak) / kMiB, static_cast<double>(peak_private) / kMiB,
                static_cast<double>(buffer_bytes) / kMiB);
    return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    CLI::App* cmd = app.add_subcommand("bench", "Time every pass over many frames: median, min, max, triangles/s, peak memory");
    add_render_options(cmd, o->render);
    cmd->add_option("--frames", o->frames, "timed frames")->capture_default_str();
    cmd->add_option("--warmup", o->warmup, "untimed frames first")->capture_default_str();
    cmd->add_flag("--json", o->json, "print JSON (passes[], frame, triangles_per_s, peak_rss_bytes, peak_private_bytes, buffer_bytes) instead of a table");
    return [o] { return run_bench(*o); };
}

}  // namespace tessera::cli
