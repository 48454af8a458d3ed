#pragma once
// `tessera view SCENE`: the live window (SDL2, OpenGL 3, Dear ImGui). The engine knows
// nothing of it: this part is built only where SDL2 and Dear ImGui are installed, and it
// renders through render_frame as `tessera render` does (docs/live-view.md).
#include <string>

#include "cli/render_options.hpp"

namespace tessera::live {

struct LiveViewOptions {
    cli::RenderOptions render;      // the render options, as `tessera render` takes them
    std::string out = "view_out";   // where S saves the buffers
    bool echo = false;              // print each frame, pick and save on stdout (for scripts and tests)
    bool continuous = false;        // render every frame even when nothing changed (the fps benchmark)
    int frames = 0;                 // quit after this many rendered frames (0: when the window closes)
    // Lab mode (live/lab_view.hpp): the lab (a number or a name), the folder of labs.txt, and
    // the grade to show (default out/<lab>, where scripts/lab.sh grade writes it).
    std::string lab, labs_dir = "labs", grade_dir;
};

// Opens the window and runs until it is closed; returns the process exit status.
int run_live_view(LiveViewOptions options);

}  // namespace tessera::live
