#pragma once
// The texture-filtering table (docs/error-vs-runtime.md, "Texture filtering"): each filter's
// albedo against a supersampled ground truth, next to the G-buffer pass's time. The truth is
// the texture integrated over each pixel's footprint by ray tracing (reference_albedo); the
// filters are what the G-buffer pass's texture unit does in one lookup per pixel.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analysis/metrics.hpp"
#include "analysis/sweep.hpp"
#include "pipeline/settings.hpp"
#include "scene/scene.hpp"

namespace tessera::analysis {

struct FilterConfig {
    TextureFilter filter = TextureFilter::Trilinear;
    int anisotropy = 1;
    std::string name() const;  // "nearest", "trilinear", "anisotropic 8x", ...
    std::string file() const;  // its image's file name stem
};

// Nearest and bilinear without mipmaps, trilinear, and trilinear with 2, 4, 8 and 16 probes.
std::vector<FilterConfig> standard_filters();

struct FilterSweepSettings {
    RenderSettings base;  // size, camera, threads
    int rays_per_axis = 16;
    int runs = 5;
    std::vector<FilterConfig> filters = standard_filters();
};

struct FilterRow {
    FilterConfig config;
    TimeStats time;          // the G-buffer pass, median of the runs
    ErrorMetrics error;      // sRGB-encoded albedo against the truth's, over covered pixels
    ImageRGB32F display;     // the albedo, sRGB-encoded, [0, 1]
    bool pareto = false;
};

struct FilterSweepResult {
    std::string scene;
    int width = 0, height = 0;
    double truth_ms = 0.0;
    std::size_t covered = 0;
    ImageRGB32F truth_display;  // sRGB-encoded
    std::vector<FilterRow> rows;
};

FilterSweepResult run_filter_sweep(const Scene& scene, const FilterSweepSettings& settings,
                                   const std::function<void(const std::string&, int, int)>& progress);

// filters.csv, error_vs_time.svg/.png, report.md, truth.png and each filter's albedo and
// error map, each written atomically.
std::vector<std::filesystem::path> write_filter_sweep(const std::filesystem::path& dir, const FilterSweepResult& result,
                                                      const FilterSweepSettings& settings);

}  // namespace tessera::analysis
