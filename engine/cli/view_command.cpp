// tessera view SCENE [render options]: the live window (engine/live/). Built only where SDL2
// and Dear ImGui are installed; elsewhere the command says so and how to get it.
#include "cli/commands.hpp"
#include "cli/render_options.hpp"
#include "core/error.hpp"
#include "live/live_view.hpp"  // the options only: no SDL in this header

namespace tessera::cli {

Command add_view_command(CLI::App& app) {
    // The render options are registered through their shared pointer (add_render_options);
    // the window's own options bind straight into the struct run_live_view takes.
    auto render = std::make_shared<RenderOptions>();
    auto view = std::make_shared<live::LiveViewOptions>();
    CLI::App* cmd = app.add_subcommand("view", "Open SCENE in a live window: every buffer, every option, orbit and fly, pixel inspector (F1: keys)");
    add_render_options(cmd, render);
    cmd->add_option("--out", view->out, "where S saves the buffers (as tessera render writes them)")->capture_default_str();
    cmd->add_flag("--echo", view->echo, "print each frame, picked pixel, save and control position on stdout (for scripts)");
    cmd->add_flag("--continuous", view->continuous, "render every frame, even when nothing changed (frames per second)");
    cmd->add_option("--frames", view->frames, "quit after this many rendered frames (0: when the window is closed)")->capture_default_str();
    return [render, view]() -> int {
#ifdef TESSERA_LIVE_VIEW
        view->render = *render;
        return live::run_live_view(*view);
#else
        (void)render, (void)view;
        throw InputError("tessera view: this tessera was built without SDL2 and Dear ImGui (scripts/install-deps.sh installs "
                         "libsdl2-dev and libimgui-dev; then configure and build again)");
#endif
    };
}

}  // namespace tessera::cli
