// tessera trace SCENE --pixel X,Y: one pixel through every stage (docs/debugging.md).
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "debug/pixel_trace.hpp"
#include "io/atomic_file.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

struct TraceOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    std::string pixel;
    std::string json;
};

int run_trace(TraceOptions& o) {
    int x = -1, y = -1;
    if (std::sscanf(o.pixel.c_str(), "%d,%d", &x, &y) != 2) throw InputError("--pixel '" + o.pixel + "': expected X,Y");
    const RenderSettings s = resolve_render_settings(*o.render);
    if (x < 0 || y < 0 || x >= s.width || y >= s.height)
        throw InputError("--pixel " + o.pixel + ": outside the " + std::to_string(s.width) + "x" + std::to_string(s.height) + " image");
    const Scene scene = load_scene(o.render->scene);
    const debug::PixelTrace t = debug::trace_pixel(scene, s, x, y);
    std::fputs(debug::trace_text(t).c_str(), stdout);
    if (!o.json.empty()) {
        io::write_text_atomically(o.json, debug::trace_json(t));
        std::printf("\nwrote %s\n", o.json.c_str());
    }
    return 0;
}

}  // namespace

Command add_trace_command(CLI::App& app) {
    auto o = std::make_shared<TraceOptions>();
    CLI::App* cmd = app.add_subcommand("trace", "Follow one pixel through every stage: fragments, SSAO samples, blur taps, lights");
    add_render_options(cmd, o->render);
    cmd->add_option("--pixel", o->pixel, "X,Y: the pixel to trace (0,0 = top left)")->required();
    cmd->add_option("--json", o->json, "also write the trace as JSON to this file");
    return [o] { return run_trace(*o); };
}

}  // namespace tessera::cli
