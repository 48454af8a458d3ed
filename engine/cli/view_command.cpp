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
    cmd->add_option("--lab", view->lab, "lab mode: the lab's graded images, yours and the reference (R), their difference (D); LAB as scripts/lab.sh takes it");
    cmd->add_option("--labs", view->labs_dir, "lab mode: the folder of labs.txt")->capture_default_str();
    cmd->add_option("--grade", view->grade_dir, "lab mode: the grade to show (the grader's --out folder; default out/LAB)");
    // In lab mode the scene may be left out: the live render is then the Cornell box, the
    // scene every lab's images come from.
    cmd->get_option("scene")->required(false);
    return [render, view]() -> int {
        if (render->scene.empty()) {
            if (view->lab.empty()) throw InputError("tessera view: give a SCENE (a .gltf/.glb file, or 'cornell')");
            render->scene = "cornell";
        }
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
