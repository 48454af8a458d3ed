// tessera render SCENE [options]: one frame through every stage, each stage's image written.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "io/frame_writer.hpp"
#include "io/viewer.hpp"
#include "pipeline/renderer.hpp"
#include "scene/scene_source.hpp"

namespace tessera::cli {
namespace {

struct RenderCommandOptions {
    std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
    std::string out = "out";
    std::vector<std::string> outputs;
    bool quiet = false;
    bool viewer = false;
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

int run_render(RenderCommandOptions& o) {
    RenderSettings& s = o.render->settings;
    for (const auto& item : o.outputs)
        if (!item.empty()) s.outputs.push_back(item);
    if (!o.break_pixel.empty()) parse_break_pixel(o.break_pixel, s);
    resolve_render_settings(*o.render);
    const Scene scene = load_scene(o.render->scene);
    const FrameResult frame = render_frame(scene, s);
    auto written = io::write_frame(o.out, frame);
    if (o.viewer) written.push_back(io::write_viewer(o.out, frame));
    if (o.quiet) return 0;
    double total = 0.0;
    std::printf("tessera: %s, %dx%d, %u thread(s), %dx%d tiles, camera '%s'\n", scene.source.c_str(), s.width, s.height,
                s.threads, s.tile.width, s.tile.height, frame.report.camera.c_str());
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
    auto o = std::make_shared<RenderCommandOptions>();
    CLI::App* cmd = app.add_subcommand("render", "Render SCENE through G-buffer, SSAO, blur, lighting and composite");
    add_render_options(cmd, o->render);
    cmd->add_option("--out", o->out, "output directory")->capture_default_str();
    std::string names;
    for (const std::string& n : all_output_names()) names.append(names.empty() ? "" : ",").append(n);
    cmd->add_option("--outputs", o->outputs, "comma-separated outputs: " + names)->delimiter(',');
    cmd->add_option("--break-pixel", o->break_pixel,
                    "X,Y[:STAGE]: call tessera_debug_break() before that pixel's shader (STAGE: gbuffer, ssao, blur, lighting, composite)");
    cmd->add_flag("--viewer", o->viewer, "also write index.html: every stage, zoom, and every buffer's value at the pixel under the mouse");
    cmd->add_flag("--quiet", o->quiet, "print nothing on success");
    return [o] { return run_render(*o); };
}

}  // namespace tessera::cli
