#pragma once
// The options every command that renders a frame accepts (render, trace-like references,
// sweep): scene, size, camera, threads, SSAO settings, lighting. One definition, so
// `tessera reference-ao cornell --width 320` means what `tessera render cornell --width 320`
// means.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "pipeline/settings.hpp"

namespace tessera::cli {

struct RenderOptions {
    std::string scene;
    RenderSettings settings;
    std::string method = "kernel";
    std::string kernel = "biased";
    std::string noise = "4x4";
    std::string resolution = "full";
    std::string blur = "box4";
    std::string depth = "standard";
    std::string ao_apply = "ambient";
    bool no_ssao = false;
};

// Registers SCENE and the shared options on `cmd`; the values land in `o`.
void add_render_options(CLI::App* cmd, const std::shared_ptr<RenderOptions>& o);

// Turns the parsed strings into settings and validates them (InputError naming the option).
RenderSettings resolve_render_settings(RenderOptions& o);

}  // namespace tessera::cli
