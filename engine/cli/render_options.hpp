#pragma once
// The options every command that renders a frame accepts (render, trace-like references,
// sweep, view): scene, size, camera, threads, SSAO settings, lighting. One definition, so
// `tessera reference-ao cornell --width 320` means what `tessera render cornell --width 320`
// means, and the live viewer's controls are these options, iterated (choice_options,
// number_options), not a second list.
#include <memory>
#include <string>
#include <vector>

#include "pipeline/settings.hpp"

namespace CLI {
class App;
}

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
    std::string texture_filter = "sampler";
    std::string brdf = "auto";
    std::string tile = "2048x16";  // N (a square) or WxH; RenderSettings::tile says why this default
    bool no_ssao = false;
};

// An option that names one of a few choices (--ssao-method kernel|gtao).
struct ChoiceOption {
    const char* flag;   // "--ssao-method"
    const char* label;  // a control's caption: "SSAO method"
    std::string RenderOptions::*value;
    std::vector<std::string> choices;  // the first is the default
    const char* help;
    std::vector<std::string> aliases = {};  // old names the command line still accepts
};

// A numeric option of the settings (--ssao-radius 0.1); `lo`, `hi` bound a slider (the
// command line accepts any value validate() accepts).
struct NumberOption {
    const char* flag;
    const char* label;
    float& (*real)(RenderSettings&);  // exactly one of real and integer is set
    int& (*integer)(RenderSettings&);
    float lo, hi;
    bool logarithmic;  // a slider over a range of magnitudes (radius, exposure)
    const char* help;
};

const std::vector<ChoiceOption>& choice_options();
const std::vector<NumberOption>& number_options();

// Registers SCENE and the shared options on `cmd`; the values land in `o`.
void add_render_options(CLI::App* cmd, const std::shared_ptr<RenderOptions>& o);

// Turns the parsed strings into settings and validates them (InputError naming the option).
RenderSettings resolve_render_settings(RenderOptions& o);

}  // namespace tessera::cli
