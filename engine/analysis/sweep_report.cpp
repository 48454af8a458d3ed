// The sweep's outputs: sweep.csv, the charts, report.md and the images behind them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "analysis/chart.hpp"
#include "analysis/sweep.hpp"
#include "io/atomic_file.hpp"
#include "io/buffer_views.hpp"
#include "io/image_io.hpp"

namespace tessera::analysis {
namespace {

std::string fmt(const char* f, double v) { return format_number(f, v); }

std::string csv(const SweepResult& r) {
    std::string s =
        "configuration,method,kernel,samples,noise,blur,resolution,median_ms,min_ms,max_ms,rmse,mae,bias,ssim,psnr,"
        "over_0.1,edge_rmse,edge_mae,edge_bias,edge_ssim,edge_psnr,edge_over_0.1,bias_rmse,mismatch_rmse,variance_rmse,other_weighting_rmse,pareto\n";
    for (const SweepRow& row : r.rows) {
        const SweepConfig& c = row.config;
        const char* kernel = c.method != AoMethod::Kernel ? "-"
                             : c.kernel == shaders::KernelShape::Unbiased ? "unbiased"
                             : c.kernel == shaders::KernelShape::Sphere  ? "sphere"
                                                                         : "biased";
        // (Appended piece by piece: GCC 12 warns falsely on "literal" + std::string, bug 105329.)
        s += '"';
        s += c.name();
        s += "\",";
        s += ao_method_name(c.method);
        s += ',';
        s += kernel;
        s += ',';
        s += std::to_string(c.samples);
        s += c.noise ? ",4x4," : ",none,";
        s += c.blur == BlurMode::None ? "none," : c.blur == BlurMode::Bilateral ? "bilateral," : "box4,";
        s += c.half_resolution ? "half," : "full,";
        for (double v : {row.time.median_ms, row.time.min_ms, row.time.max_ms}) s += fmt("%.4f", v) + ",";
        for (const ErrorMetrics* m : {&row.all, &row.edges})
            for (double v : {m->rmse, m->mae, m->bias, m->ssim, m->psnr, m->over_threshold}) s += fmt("%.6g", v) + ",";
        s += fmt("%.6g", row.bias_rmse) + "," + fmt("%.6g", row.mismatch_rmse) + "," + fmt("%.6g", row.variance_rmse) + "," + fmt("%.6g", row.other_weighting_rmse) + "," +
             (row.pareto ? "1" : "0") + "\n";
    }
    return s;
}

Chart error_chart(const SweepResult& r) {
    Chart c;
    c.title = "AO error against run time: " + r.scene + ", " + std::to_string(r.width) + "x" + std::to_string(r.height);
    c.x_label = "SSAO + blur time, ms (median)";
    c.y_label = "RMSE vs ray-traced AO";
    std::map<std::string, std::size_t> index;
    std::vector<ChartPoint> all;
    for (const SweepRow& row : r.rows) {
        const std::string fam = row.config.family();
        if (!index.count(fam)) {
            index[fam] = c.series.size();
            c.series.push_back({fam, {}, true, false});
        }
        c.series[index[fam]].points.push_back({row.time.median_ms, row.all.rmse, std::to_string(row.config.samples)});
        all.push_back({row.time.median_ms, row.all.rmse, ""});
    }
    ChartSeries front{"Pareto front", {}, false, true};
    for (std::size_t i : pareto_front(all)) front.points.push_back(all[i]);
    c.series.push_back(front);
    return c;
}

Chart realism_chart(const SweepResult& r) {
    const WholeImage& w = r.whole;
    Chart c;
    c.title = "Whole-image error against run time: " + r.scene;
    c.x_label = "frame time, ms";
    c.y_label = "RMSE vs path-traced reference (display values)";
    ChartSeries path{"path tracer (spp)", {}, true, false};
    for (const PathPoint& p : w.path) path.points.push_back({p.ms, p.rmse, std::to_string(p.spp)});
    c.series.push_back(path);
    for (const DeferredVariant& v : w.deferred) c.series.push_back({v.name, {{v.time.median_ms, v.vs_path.rmse, ""}}, false, false});
    // The reference's own noise: the floor of everything measured against it.
    double lo = w.deferred.front().time.median_ms, hi = lo;
    for (const ChartSeries& series : c.series)
        for (const ChartPoint& p : series.points) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    c.series.push_back({"reference's own noise", {{lo, w.path_reference_noise, ""}, {hi, w.path_reference_noise, ""}}, false, true});
    return c;
}

std::string report(const SweepResult& r, const SweepSettings& s) {
    std::string m = "# Error against run time: " + r.scene + ", " + std::to_string(r.width) + "x" + std::to_string(r.height) + "\n\n";
    double max_se = 0.0, mean_se = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            if (r.position.at(x, y).w != 0.0f) {
                const double se = r.ground_truth.at(x, y).y;
                max_se = std::max(max_se, se), mean_se += se, ++n;
            }
    if (n) mean_se /= static_cast<double>(n);
    m += "Ground truth: " + std::string(s.weighting == reference::AoWeighting::Cosine ? "cosine-weighted" : "uniform-weighted") +
         " ray-traced AO (Embree), " + std::to_string(s.reference_rays) + " rays per pixel within radius " +
         fmt("%g", s.base.ssao.radius) + ", " + fmt("%.0f", r.ground_truth_ms) + " ms on " + std::to_string(s.base.threads) +
         " thread(s); per-pixel standard error mean " + fmt("%.4f", mean_se) + ", max " + fmt("%.4f", max_se) + ".\n";
    m += "Covered pixels: " + std::to_string(r.covered) + "; on a depth edge: " + std::to_string(r.edge_pixels) + ".\n";
    m += "Times are medians of " + std::to_string(s.runs) + " runs of the SSAO kernel, SSAO and blur passes. "
         "Bias = converged estimator (" + std::to_string(s.converged_samples) + " samples) vs truth; "
         "variance = configuration vs its converged estimator (both as RMSE). Mismatch = the converged estimator vs the "
         "same estimand ray-traced against only the surfaces the camera sees (what a depth buffer can hold): the part of "
         "the bias a screen-space method could remove. The rest is blindness: that restricted truth is RMSE " +
         fmt("%.4f", r.blindness_rmse) + " (bias " + fmt("%+.4f", r.blindness_bias) +
         ") from the ground truth, for every method alike. The last column is the RMSE against the "
         "other estimand (" + std::string(s.weighting == reference::AoWeighting::Cosine ? "uniform-weighted obscurance" : "cosine-weighted AO") +
         ", same rays and radius).\n\n";
    m += "![AO error against run time](error_vs_time.png)\n\n";
    m += "| configuration | median ms | min-max ms | RMSE | MAE | bias | SSIM | PSNR dB | >0.1 | edge RMSE | edge >0.1 | bias RMSE | mismatch RMSE | variance RMSE | RMSE vs " +
         std::string(s.weighting == reference::AoWeighting::Cosine ? "uniform" : "cosine") + " | Pareto |\n";
    m += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SweepRow& row : r.rows) {
        m += "| " + row.config.name() + " | " + fmt("%.2f", row.time.median_ms) + " | " + fmt("%.2f", row.time.min_ms) + "-" +
             fmt("%.2f", row.time.max_ms) + " | " + fmt("%.4f", row.all.rmse) + " | " + fmt("%.4f", row.all.mae) + " | " +
             fmt("%+.4f", row.all.bias) + " | " + fmt("%.3f", row.all.ssim) + " | " + fmt("%.1f", row.all.psnr) + " | " +
             fmt("%.1f %%", 100.0 * row.all.over_threshold) + " | " + fmt("%.4f", row.edges.rmse) + " | " +
             fmt("%.1f %%", 100.0 * row.edges.over_threshold) + " | " + fmt("%.4f", row.bias_rmse) + " | " +
             fmt("%.4f", row.mismatch_rmse) + " | " + fmt("%.4f", row.variance_rmse) + " | " + fmt("%.4f", row.other_weighting_rmse) + " | " + (row.pareto ? "yes" : "") + " |\n";
    }
    // The fronts, as a list right below the table (scripts/error-vs-runtime.sh copies both).
    m += "\n";
    const std::string fronts = describe_fronts(r);
    for (std::size_t a = 0, b; a < fronts.size(); a = b + 1) {
        b = fronts.find('\n', a);
        m += "- " + fronts.substr(a, b - a) + "\n";
    }
    if (!r.has_whole_image) return m;
    const WholeImage& w = r.whole;
    m += "\n## The whole image\n\n";
    m += std::string("The deferred `final` against a path tracer (") +
         (w.gltf_brdf ? "glTF's metallic-roughness BRDF" : "Lambertian: the scene's materials are rough dielectrics") +
         ", next-event estimation to the scene's punctual lights, " +
         (w.gltf_brdf ? "the deferred pass's sky, 1.5 x " + fmt("%g", s.base.ambient) + " above the horizon and 0.5 x below"
                      : "a uniform sky of radiance " + fmt("%g", s.base.ambient) + " = the ambient term") +
         ") at " + std::to_string(s.path_reference_spp) +
         " spp, " + fmt("%.0f", w.path_reference_ms) + " ms, tone-mapped by the same composite stage. "
         "RMSE over covered pixels, on display values in [0, 1]. The reference's own noise, from the difference of two "
         "independent halves, is RMSE " + fmt("%.4f", w.path_reference_noise) + ": errors near it are not resolved.\n\n";
    m += "![whole-image error against run time](realism_vs_time.png)\n\n";
    m += "| renderer | ms | RMSE | bias | SSIM | >0.1 |\n|---|---|---|---|---|---|\n";
    for (const DeferredVariant& v : w.deferred)
        m += "| " + v.name + " (median) | " + fmt("%.2f", v.time.median_ms) + " | " + fmt("%.4f", v.vs_path.rmse) + " | " +
             fmt("%+.4f", v.vs_path.bias) + " | " + fmt("%.3f", v.vs_path.ssim) + " | " + fmt("%.1f %%", 100.0 * v.vs_path.over_threshold) +
             " |\n";
    for (const PathPoint& p : w.path)
        m += "| path tracer, " + std::to_string(p.spp) + " spp (one run) | " + fmt("%.1f", p.ms) + " | " + fmt("%.4f", p.rmse) +
             " | | | |\n";
    // Side by side: the reference, then each variant with the map of where it is wrong.
    m += "\nEach deferred variant beside the path tracer, and where it is wrong (|error| x 8: red 1/8, yellow 1/4, white 3/8 "
         "or more):\n\n| path tracer |";
    for (const DeferredVariant& v : w.deferred) m += " " + v.name + " |";
    m += "\n|---|";
    for (std::size_t i = 0; i < w.deferred.size(); ++i) m += "---|";
    m += "\n| ![path tracer](pathtrace.png) |";
    for (const DeferredVariant& v : w.deferred) m += " ![" + v.name + "](" + v.image + ") |";
    m += "\n| |";
    for (const DeferredVariant& v : w.deferred) m += " ![error map](" + v.error_map + ") |";
    m += "\n";
    return m;
}

}  // namespace

std::string describe_fronts(const SweepResult& r) {
    std::string m;
    for (AoMethod other : {AoMethod::Kernel, AoMethod::Gtao}) {
        const FrontComparison c = compare_fronts(r.rows, AoMethod::RayMarch, other);
        m += "Pareto fronts: the ray march's against " + std::string(other == AoMethod::Kernel ? "the kernels'" : "GTAO's") + ": ";
        if (c.below_everywhere) {
            m += "below at every time budget.\n";
            continue;
        }
        m += "not below at " + fmt("%.2f", c.budget_ms) + " ms, where the best of " + ao_method_name(other) + " is " + c.other_best +
             " (RMSE " + fmt("%.4f", c.other_best_rmse) + ") and " +
             (c.best.empty() ? std::string("no ray march is that fast") : "the ray march's " + c.best + " (RMSE " + fmt("%.4f", c.best_rmse) + ")") +
             ".\n";
    }
    return m;
}

std::vector<std::filesystem::path> write_sweep(const std::filesystem::path& dir, const SweepResult& r,
                                               const SweepSettings& s) {
    io::prepare_output_directory(dir);
    std::vector<std::filesystem::path> out;
    io::write_text_atomically(dir / "sweep.csv", csv(r));
    out.push_back(dir / "sweep.csv");
    write_chart(error_chart(r), dir / "error_vs_time.svg", dir / "error_vs_time.png");
    out.push_back(dir / "error_vs_time.svg");
    out.push_back(dir / "error_vs_time.png");
    io::write_exr(dir / "ground_truth_ao.exr", r.width, r.height, 2, &r.ground_truth.data()->x, {"ao", "ao_stderr"});
    ImageR32F ao(r.width, r.height);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) ao.at(x, y) = r.ground_truth.at(x, y).x;
    io::write_png(dir / "ground_truth_ao.png", io::view_scalar(ao));
    out.push_back(dir / "ground_truth_ao.exr");
    out.push_back(dir / "ground_truth_ao.png");
    if (r.has_whole_image) {
        write_chart(realism_chart(r), dir / "realism_vs_time.svg", dir / "realism_vs_time.png");
        io::write_exr(dir / "pathtrace.exr", r.whole.path_radiance);
        io::write_png(dir / "pathtrace.png", io::view_display(r.whole.path_display));
        for (const char* f : {"realism_vs_time.svg", "realism_vs_time.png", "pathtrace.exr", "pathtrace.png"}) out.push_back(dir / f);
        for (const DeferredVariant& v : r.whole.deferred) {
            io::write_png(dir / v.image, io::view_display(v.display));
            io::write_png(dir / v.error_map, io::view_error(v.display, r.whole.path_display));
            out.push_back(dir / v.image);
            out.push_back(dir / v.error_map);
        }
    }
    io::write_text_atomically(dir / "report.md", report(r, s));
    out.push_back(dir / "report.md");
    return out;
}

}  // namespace tessera::analysis
