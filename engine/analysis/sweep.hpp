#pragma once
// The error-against-run-time sweep (docs/error-vs-runtime.md): the ray-traced ground truth
// once, then every SSAO configuration's cost (median of several runs) and its error, split
// into bias (the converged estimator against the truth) and variance (the configuration
// against its converged estimator); and the whole image, deferred against path-traced.
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "analysis/metrics.hpp"
#include "pipeline/settings.hpp"
#include "reference/reference_ao.hpp"
#include "scene/scene.hpp"

namespace tessera::analysis {

struct SweepConfig {
    AoMethod method = AoMethod::Kernel;
    shaders::KernelShape kernel = shaders::KernelShape::Biased;
    int samples = 16;
    bool noise = true;
    BlurMode blur = BlurMode::Box4;
    bool half_resolution = false;

    std::string family() const;  // everything but the sample count, e.g. "kernel biased, 4x4 noise, box4, full"
    std::string name() const;    // family() and the sample count
    SsaoSettings apply(SsaoSettings base) const;
};

// The configurations of the table: three kernels over the sample counts, GTAO, and
// the noise / blur / resolution variants of the default kernel at two sample counts.
std::vector<SweepConfig> standard_configs(const std::vector<int>& sample_counts);

struct SweepSettings {
    RenderSettings base;  // size, camera, threads, radius, bias, lighting
    int reference_rays = 256;
    reference::AoWeighting weighting = reference::AoWeighting::Cosine;
    int runs = 5;                 // timed runs per configuration (the median is reported)
    int converged_samples = 1024; // the "converged estimator" of each configuration family
    std::vector<SweepConfig> configs;
    bool whole_image = true;
    std::vector<int> path_spp = {1, 2, 4, 8, 16, 32};
    int path_reference_spp = 256;
};

struct TimeStats {
    double median_ms = 0.0, min_ms = 0.0, max_ms = 0.0;
};

struct SweepRow {
    SweepConfig config;
    TimeStats time;               // SSAO kernel + SSAO + blur passes
    ErrorMetrics all, edges;      // against the ground truth, over covered / depth-edge pixels
    double bias_rmse = 0.0;       // converged estimator vs ground truth
    double mismatch_rmse = 0.0;   // converged estimator vs the truth of visible occluders only
    double variance_rmse = 0.0;   // this configuration vs its converged estimator
    double other_weighting_rmse = 0.0;  // against the ground truth of the other weighting
    bool pareto = false;
};

struct PathPoint {
    int spp = 0;
    double ms = 0.0;
    double rmse = 0.0;  // display values, against the high-spp render
};

// One way of rendering the whole deferred frame, against the path tracer.
struct DeferredVariant {
    std::string name;  // as in the report's table and the chart's legend
    std::string image, error_map;  // its file names: the frame, and where it is wrong
    bool ssao = true;
    shaders::AoApply ao_apply = shaders::AoApply::Ambient;
    TimeStats time;     // the whole deferred frame
    ErrorMetrics vs_path;
    ImageRGB32F display;  // tone-mapped, sRGB-encoded, [0, 1]
};

// The deferred variants the sweep compares: AO on the ambient term (the default), AO on the
// whole result (the lecture's last step), and no SSAO.
std::vector<DeferredVariant> deferred_variants();

struct WholeImage {
    std::vector<DeferredVariant> deferred;
    std::vector<PathPoint> path;
    double path_reference_ms = 0.0;
    double path_reference_noise = 0.0;  // RMSE of the reference's own noise (display values)
    bool gltf_brdf = false;             // lit by glTF's BRDF (else Lambert, for rough dielectrics)
    ImageRGB32F path_display;           // tone-mapped, sRGB-encoded, [0, 1]
    ImageRGB32F path_radiance;
};

struct SweepResult {
    std::string scene;
    int width = 0, height = 0;
    double ground_truth_ms = 0.0;
    std::size_t covered = 0, edge_pixels = 0;
    reference::AoImage ground_truth;
    reference::AoImage other_ground_truth;  // the other weighting (uniform if the truth is cosine)
    // The same estimand with only the occluders the camera sees (reference/visible_occluders.hpp)
    // against the ground truth: the screen-space blindness no method can remove.
    double blindness_rmse = 0.0, blindness_bias = 0.0;
    ImageRGBA32F position;
    std::vector<SweepRow> rows;
    bool has_whole_image = false;
    WholeImage whole;
};

// Whether one method's Pareto front lies below another's at every time budget: for every t at
// which `other` has some configuration (median time <= t), `method` has one at most as slow
// with a lower RMSE. The fronts are step functions that change only at the rows' times, so
// those are the budgets checked. Where it does not hold, the first (smallest) budget where it
// fails, with each method's best configuration there (`best` is empty when `method` has none
// yet).
struct FrontComparison {
    bool below_everywhere = true;
    double budget_ms = 0.0;
    std::string best, other_best;
    double best_rmse = 0.0, other_best_rmse = 0.0;
};
FrontComparison compare_fronts(const std::vector<SweepRow>& rows, AoMethod method, AoMethod other);
// The ray march's front against the kernels' (every shape and variant) and GTAO's, in words:
// a line each, for the report and the command's output.
std::string describe_fronts(const SweepResult& result);

// Called as work completes: what was just done, steps done, steps in all.
using SweepProgress = std::function<void(const std::string& what, int done, int total)>;

SweepResult run_sweep(const Scene& scene, const SweepSettings& settings, const SweepProgress& progress);

// sweep.csv, error_vs_time.svg/.png, realism_vs_time.svg/.png, report.md and the images
// (ground truth, path-traced reference, error map), each written atomically.
std::vector<std::filesystem::path> write_sweep(const std::filesystem::path& dir, const SweepResult& result,
                                               const SweepSettings& settings);

TimeStats time_stats(std::vector<double> ms);

// The summed time of the named passes of a frame (0 for those that did not run).
double pass_ms(const FrameReport& report, std::initializer_list<const char*> names);

// One number printf-formatted, for the reports' tables ("%.2f").
std::string format_number(const char* format, double value);

}  // namespace tessera::analysis
