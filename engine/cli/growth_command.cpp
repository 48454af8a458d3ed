// tessera growth --out DIR: how every pass's time grows with the triangles and with the pixels
// (docs/performance.md, "Cost against work").
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>

#include "analysis/growth.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pipeline/settings.hpp"
#include "raster/fixed_point.hpp"

namespace tessera::cli {
namespace {

struct GrowthOptions {
    analysis::GrowthSettings growth;
    unsigned threads = 2;
    int width = 1280, height = 720, samples = 16;
    std::vector<std::string> sizes = {"640x360", "960x540", "1280x720", "1920x1080", "2560x1440", "3840x2160"};
    std::string only = "both";
    std::string out = "out/growth";
};

std::pair<int, int> parse_size(const std::string& s) {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x')
        throw InputError("--sizes " + s + ": expected WIDTHxHEIGHT");
    if (w < 1 || h < 1 || w > raster::kMaxViewport || h > raster::kMaxViewport)
        throw InputError("--sizes " + s + ": width and height must be in [1, " + std::to_string(raster::kMaxViewport) + "]");
    return {w, h};
}

void write_study(const std::filesystem::path& dir, const analysis::GrowthStudy& g) {
    const std::string name = "growth_" + g.work;
    io::write_text_atomically(dir / (name + ".csv"), analysis::growth_csv(g));
    analysis::write_chart(analysis::growth_chart(g), dir / (name + ".svg"), dir / (name + ".png"));
    std::printf("%s\n", analysis::growth_markdown(g).c_str());
    std::fflush(stdout);
}

int run_growth(GrowthOptions& o) {
    analysis::GrowthSettings& s = o.growth;
    if (s.frames < 1 || s.frames > 1000) throw InputError("--frames: must be in [1, 1000]");
    if (s.warmup < 0 || s.warmup > 1000) throw InputError("--warmup: must be in [0, 1000]");
    s.base.threads = o.threads;
    s.base.width = o.width, s.base.height = o.height;
    s.base.ssao.samples = o.samples;
    validate(s.base);
    s.sizes.clear();
    for (const std::string& size : o.sizes) {
        RenderSettings r = s.base;
        std::tie(r.width, r.height) = parse_size(size);
        validate(r);
        s.sizes.emplace_back(r.width, r.height);
    }
    io::prepare_output_directory(o.out);
    ThreadPool pool(o.threads);  // one pool for every frame of the study
    auto progress = [](const std::string& what) { std::fprintf(stderr, "growth: %s\n", what.c_str()); };
    std::printf("growth: %u thread(s), medians of %d frames after %d warm-up\n\n", o.threads, s.frames, s.warmup);
    std::fflush(stdout);
    if (o.only != "pixels") write_study(o.out, analysis::measure_triangle_growth(s, pool, progress));
    if (o.only != "triangles") write_study(o.out, analysis::measure_pixel_growth(s, pool, progress));
    return 0;
}

}  // namespace

Command add_growth_command(CLI::App& app) {
    auto o = std::make_shared<GrowthOptions>();
    CLI::App* cmd = app.add_subcommand("growth", "Time every pass against triangle count (spheres_grid:N) and pixel count, with linear fits");
    cmd->add_option("--out", o->out, "output directory (growth_triangles.csv/.svg/.png, growth_pixels.*)")->capture_default_str();
    cmd->add_option("--grids", o->growth.grids, "spheres per axis of each sphere grid (1984 N^3 + 32 triangles)")
        ->delimiter(',')->check(CLI::Range(1, 64))->capture_default_str();
    cmd->add_option("--sizes", o->sizes, "resolutions of the pixel study, WIDTHxHEIGHT")->delimiter(',')->capture_default_str();
    cmd->add_option("--pixel-scene", o->growth.pixel_scene, "the pixel study's scene (a built-in name or a glTF file)")->capture_default_str();
    cmd->add_option("--width", o->width, "the triangle study's width")->capture_default_str();
    cmd->add_option("--height", o->height, "the triangle study's height")->capture_default_str();
    cmd->add_option("--threads", o->threads, "threads, the calling one included")->capture_default_str();
    cmd->add_option("--ssao-samples", o->samples, "SSAO kernel size")->capture_default_str();
    cmd->add_option("--frames", o->growth.frames, "timed frames per point")->capture_default_str();
    cmd->add_option("--warmup", o->growth.warmup, "untimed frames first")->capture_default_str();
    cmd->add_option("--only", o->only, "one study")->check(CLI::IsMember({"triangles", "pixels", "both"}))->capture_default_str();
    return [o] { return run_growth(*o); };
}

}  // namespace tessera::cli
