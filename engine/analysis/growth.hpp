#pragma once
// How a frame's cost grows with its work (docs/performance.md, "Cost against work"): every
// pass's median time at each size of one kind of work, and a straight-line fit of each.
// Triangles: the sphere grid with 1 to N^3 spheres (spheres_grid:N) at one resolution, so the
// screen passes' work stays fixed and the G-buffer's front end grows. Pixels: one scene of
// fixed geometry at growing resolutions, so the screen passes grow.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/chart.hpp"
#include "core/thread_pool.hpp"
#include "pipeline/settings.hpp"

namespace tessera::analysis {

struct GrowthSettings {
    RenderSettings base;                                  // threads, SSAO, resolution of the triangle study
    std::vector<int> grids = {2, 3, 4, 6, 8, 10, 13, 17};  // spheres per axis: 16 k to 9.7 M triangles
    std::vector<std::pair<int, int>> sizes = {{640, 360}, {960, 540}, {1280, 720}, {1920, 1080}, {2560, 1440}, {3840, 2160}};
    std::string pixel_scene = "cornell";
    int frames = 5, warmup = 2;
};

struct GrowthPoint {
    std::string label;                 // "spheres_grid:8" or "1280x720"
    double work = 0.0;                 // triangles submitted, or pixels
    std::vector<double> median_ms;     // per stage (GrowthStudy::stages), then the frame
};

// y = intercept + slope x, by least squares, and its coefficient of determination.
struct LinearFit {
    double intercept = 0.0, slope = 0.0, r2 = 0.0;
};
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
// The exponent b of y = a x^b, by least squares on the logarithms (1: linear growth).
double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y);

struct GrowthStudy {
    std::string work;                  // "triangles" or "pixels"
    std::vector<std::string> stages;   // the passes, then "frame"
    std::vector<GrowthPoint> points;
};

// `progress` hears each point's label as it is measured.
GrowthStudy measure_triangle_growth(const GrowthSettings& s, ThreadPool& pool, const std::function<void(const std::string&)>& progress = {});
GrowthStudy measure_pixel_growth(const GrowthSettings& s, ThreadPool& pool, const std::function<void(const std::string&)>& progress = {});

// The study as a CSV (one row per point), as a markdown table of the medians followed by one
// of the fits (for each stage: the fixed time and the time per unit of work of a linear fit,
// its R^2, and the power-law exponent over the points of the last decade of work), and as a
// log-log chart of every stage.
std::string growth_csv(const GrowthStudy& g);
std::string growth_markdown(const GrowthStudy& g);
Chart growth_chart(const GrowthStudy& g);

}  // namespace tessera::analysis
