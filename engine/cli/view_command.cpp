// tessera view SCENE [render options]: the live window (engine/live/). Built only where SDL2
// and Dear ImGui are installed; elsewhere the command says so and how to get it.
#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#ifdef TESSERA_LIVE_VIEW
#include "live/live_view.hpp"
#endif

namespace tessera::cli {

Command add_view_command(CLI::App& app) {
    struct ViewOptions {
        std::shared_ptr<RenderOptions> render = std::make_shared<RenderOptions>();
        std::string out = "view_out";
        bool echo = false, continuous = false;
        int frames = 0;
    };
    auto o = std::make_shared<ViewOptions>();
    CLI::App* cmd = app.add_subcommand("view", "Open SCENE in a live window: every buffer, every option, orbit and fly, pixel inspector (F1: keys)");
    add_render_options(cmd, o->render);
    cmd->add_option("--out", o->out, "where S saves the buffers (as tessera render writes them)")->capture_default_str();
    cmd->add_flag("--echo", o->echo, "print each frame, picked pixel, save and control position on stdout (for scripts)");
    cmd->add_flag("--continuous", o->continuous, "render every frame, even when nothing changed (frames per second)");
    cmd->add_option("--frames", o->frames, "quit after this many rendered frames (0: when the window is closed)")->capture_default_str();
    return [o]() -> int {
#ifdef TESSERA_LIVE_VIEW
        live::LiveViewOptions v;
        v.render = *o->render;
        v.out = o->out;
        v.echo = o->echo;
        v.continuous = o->continuous;
        v.frames = o->frames;
        return live::run_live_view(std::move(v));
#else
        throw InputError("tessera view: this tessera was built without SDL2 and Dear ImGui (scripts/install-deps.sh installs "
                         "libsdl2-dev and libimgui-dev; then configure and build again)");
#endif
    };
}

}  // namespace tessera::cli
