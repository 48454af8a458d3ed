#include "cli/render_options.hpp"

#include <charconv>
#include <thread>

#include <CLI/CLI.hpp>

#include "core/error.hpp"

namespace tessera::cli {

const std::vector<ChoiceOption>& choice_options() {
    static const std::vector<ChoiceOption> options = {
        {"--ssao-method", "SSAO method", &RenderOptions::method, {"kernel", "gtao", "raymarch"},
         "kernel: the lecture's SSAO; gtao: horizon-based (Jimenez 2016); raymarch: cosine-weighted rays marched through the "
         "depth buffer"},
        {"--ssao-kernel", "Kernel", &RenderOptions::kernel, {"biased", "unbiased", "sphere"},
         "kernel: centre-biased hemisphere, unbiased hemisphere (random lengths only; 'uniform', its old name, still works), full sphere",
         {"uniform"}},
        {"--ssao-noise", "Noise", &RenderOptions::noise, {"4x4", "none"}, "per-pixel kernel rotation: the 4x4 noise texture, or none"},
        {"--ssao-resolution", "AO resolution", &RenderOptions::resolution, {"full", "half"},
         "AO at every pixel (full) or every other pixel (half)"},
        {"--blur", "Blur", &RenderOptions::blur, {"box4", "bilateral", "none"}, "AO blur: 4x4 box, depth-aware 4x4, or none"},
        {"--depth", "Depth", &RenderOptions::depth, {"standard", "reversed"},
         "depth buffer: standard (GL) or reversed (float reversed-Z)"},
        {"--texture-filter", "Texture filter", &RenderOptions::texture_filter, {"sampler", "nearest", "bilinear", "trilinear"},
         "how textures are filtered: as each texture's glTF sampler says, or one filter for all"},
        {"--brdf", "BRDF", &RenderOptions::brdf, {"auto", "blinn-phong", "metallic-roughness"},
         "what reflects the light: glTF's metallic-roughness BRDF where a material is not a rough dielectric (auto), or one for all"},
        {"--ao-apply", "AO applies to", &RenderOptions::ao_apply, {"ambient", "all"},
         "what the AO darkens: the ambient term, or all of the lighting (the lecture's last step)"},
    };
    return options;
}

const std::vector<NumberOption>& number_options() {
    static const std::vector<NumberOption> options = {
        {"--ssao-samples", "Samples", nullptr, [](RenderSettings& s) -> int& { return s.ssao.samples; }, 1, 64, false,
         "SSAO kernel size (GTAO: depth taps)"},
        {"--ssao-radius", "Radius", [](RenderSettings& s) -> float& { return s.ssao.radius; }, nullptr, 0.005f, 2.0f, true,
         "SSAO radius in scene units"},
        {"--ssao-bias", "Bias", [](RenderSettings& s) -> float& { return s.ssao.bias; }, nullptr, 0.0f, 0.05f, false,
         "SSAO depth bias in scene units"},
        {"--ssao-center-offset", "Centre offset", [](RenderSettings& s) -> float& { return s.ssao.center_offset; }, nullptr, 0.0f,
         0.05f, false, "move P toward the camera by this fraction before sampling (grazing-angle fix)"},
        {"--ssao-thickness", "Thickness", [](RenderSettings& s) -> float& { return s.ssao.thickness; }, nullptr, 0.0f, 2.0f, false,
         "raymarch: how deep a surface in the depth buffer is taken to be, in scene units (0 = the radius)"},
        {"--anisotropy", "Anisotropy", nullptr, [](RenderSettings& s) -> int& { return s.anisotropy; }, 1, 16, false,
         "anisotropic filtering: at most this many probes per texture lookup (1 = off)"},
        {"--exposure", "Exposure", [](RenderSettings& s) -> float& { return s.exposure; }, nullptr, 0.05f, 20.0f, true,
         "exposure multiplier before tone mapping"},
        {"--ambient", "Ambient", [](RenderSettings& s) -> float& { return s.ambient; }, nullptr, 0.0f, 2.0f, false, "ambient term k_a"},
    };
    return options;
}

void add_render_options(CLI::App* cmd, const std::shared_ptr<RenderOptions>& o) {
    o->settings.threads = std::max(1u, std::thread::hardware_concurrency());
    cmd->add_option("scene", o->scene, "a .gltf/.glb file, or a built-in scene: 'cornell' (the Cornell box), 'plane' (texture filtering), 'spheres_grid' (1 M triangles)")->required();
    cmd->add_option("--width", o->settings.width, "image width in pixels")->capture_default_str();
    cmd->add_option("--height", o->settings.height, "image height in pixels")->capture_default_str();
    cmd->add_option("--threads", o->settings.threads, "threads, the calling one included; 0 runs everything on the calling thread, one pixel at a time")
        ->capture_default_str();
    cmd->add_option("--tile", o->tile, "tile size in pixels: WxH, or N for NxN (the image is the same for any)")->capture_default_str();
    cmd->add_flag("--scalar-shaders", o->settings.scalar_shaders,
                  "run every shader one pixel at a time (its scalar instantiation: the same image, slower)");
    cmd->add_option("--lanes", o->settings.lanes,
                    "the lane width worker threads run the shaders on: auto (the widest), avx512x16, avx2x8 or sse2x4")
        ->capture_default_str();
    cmd->add_option("--camera", o->settings.camera, "camera index in traversal order (default: the first)");
    for (const ChoiceOption& c : choice_options()) {
        std::vector<std::string> accepted = c.choices;
        accepted.insert(accepted.end(), c.aliases.begin(), c.aliases.end());
        cmd->add_option(c.flag, (*o).*c.value, c.help)->check(CLI::IsMember(accepted))->capture_default_str();
    }
    for (const NumberOption& n : number_options()) {
        if (n.real) cmd->add_option(n.flag, n.real(o->settings), n.help)->capture_default_str();
        else cmd->add_option(n.flag, n.integer(o->settings), n.help)->capture_default_str();
    }
    cmd->add_flag("--no-camera-relative", [o](std::int64_t) { o->settings.camera_relative = false; },
                  "compose model-view in float (shows the precision loss far from the origin)");
    cmd->add_flag("--no-ssao", o->no_ssao, "leave out SSAO and its blur (ambient is unoccluded)");
    cmd->add_option("--seed", o->settings.ssao.seed, "seed of the SSAO kernel and noise")->capture_default_str();
    cmd->add_flag("--no-cull", [o](std::int64_t) { o->settings.cull_back_faces = false; }, "draw back faces too");
    cmd->add_option_function<std::uint64_t>(
        "--memory-budget", [o](std::uint64_t mib) { o->settings.memory_budget = mib << 20; },
        "refuse frames estimated to need more MiB than this (default: 3/4 of RAM, at most 8192)");
    cmd->add_option("--max-triangles", o->settings.max_triangles, "refuse scenes with more triangles")->capture_default_str();
}

namespace {

// "WxH" or "N" (N x N); validate() checks the range.
raster::TileSize parse_tile(const std::string& text) {
    const auto number = [&](const std::string& part) {
        int v = -1;
        const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), v);
        if (error != std::errc{} || end != part.data() + part.size() || v < 0) throw InputError("--tile '" + text + "': expected WxH or N, in pixels");
        return v;
    };
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return raster::TileSize(number(text));
    return {number(text.substr(0, x)), number(text.substr(x + 1))};
}

}  // namespace

RenderSettings resolve_render_settings(RenderOptions& o) {
    RenderSettings& s = o.settings;
    s.tile = parse_tile(o.tile);
    s.ssao.enabled = !o.no_ssao;
    for (AoMethod m : {AoMethod::Kernel, AoMethod::Gtao, AoMethod::RayMarch})
        if (o.method == ao_method_name(m)) s.ssao.method = m;
    s.ssao.kernel = o.kernel == "unbiased" || o.kernel == "uniform" ? shaders::KernelShape::Unbiased
                    : o.kernel == "sphere" ? shaders::KernelShape::Sphere
                                           : shaders::KernelShape::Biased;
    s.ssao.noise = o.noise != "none";
    s.ssao.half_resolution = o.resolution == "half";
    s.blur = o.blur == "none" ? BlurMode::None : (o.blur == "bilateral" ? BlurMode::Bilateral : BlurMode::Box4);
    s.depth = o.depth == "reversed" ? DepthMode::Reversed : DepthMode::Standard;
    s.texture_filter = o.texture_filter == "nearest"     ? TextureFilter::Nearest
                       : o.texture_filter == "bilinear"  ? TextureFilter::Bilinear
                       : o.texture_filter == "trilinear" ? TextureFilter::Trilinear
                                                         : TextureFilter::Sampler;
    s.brdf = o.brdf == "blinn-phong"          ? BrdfChoice::BlinnPhong
             : o.brdf == "metallic-roughness" ? BrdfChoice::MetallicRoughness
                                              : BrdfChoice::Auto;
    s.ao_apply = o.ao_apply == "all" ? shaders::AoApply::All : shaders::AoApply::Ambient;
    validate(s);
    return s;
}

}  // namespace tessera::cli
