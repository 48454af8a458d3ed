#include "analysis/filter_sweep.hpp"

#include <chrono>
#include <cstdio>

#include "analysis/chart.hpp"
#include "core/color.hpp"
#include "io/atomic_file.hpp"
#include "io/buffer_views.hpp"
#include "io/image_io.hpp"
#include "pipeline/renderer.hpp"
#include "reference/reference_albedo.hpp"

namespace tessera::analysis {
namespace {

std::string fmt(const char* f, double v) { return format_number(f, v); }

// Linear colour to the display values the albedo buffer holds (its sRGB encoding, [0, 1]).
ImageRGB32F encoded(const ImageRGB32F& linear) {
    ImageRGB32F out(linear.width(), linear.height());
    for (int y = 0; y < linear.height(); ++y)
        for (int x = 0; x < linear.width(); ++x) {
            const glm::vec3 c = glm::clamp(linear.at(x, y), 0.0f, 1.0f);
            out.at(x, y) = {linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)};
        }
    return out;
}

// The G-buffer's albedo (GL_SRGB8_ALPHA8 codes) as display values.
ImageRGB32F display_of(const ImageRGBA8& albedo) {
    ImageRGB32F out(albedo.width(), albedo.height());
    for (int y = 0; y < albedo.height(); ++y)
        for (int x = 0; x < albedo.width(); ++x) out.at(x, y) = glm::vec3(glm::vec3(albedo.at(x, y)) / 255.0f);
    return out;
}


// Crops of the same region from each picture, stacked top to bottom: a quarter of the width
// around the centre and a sixth of the height from the horizon down (the first covered row),
// where the filters differ most.
ImageRGBA8 horizon_strip(const std::vector<const ImageRGB32F*>& pictures, const ImageRGB32F& truth) {
    const int w = truth.width(), h = truth.height();
    int top = 0;
    while (top < h - 1 && truth.at(w / 2, top) == glm::vec3(0.0f)) ++top;
    const int cw = std::max(1, w / 4), ch = std::max(1, std::min(h / 6, h - top)), x0 = (w - cw) / 2;
    ImageRGBA8 out(cw, ch * static_cast<int>(pictures.size()));
    for (std::size_t k = 0; k < pictures.size(); ++k) {
        const ImageRGBA8 view = io::view_display(*pictures[k]);
        for (int y = 0; y < ch; ++y)
            for (int x = 0; x < cw; ++x) out.at(x, static_cast<int>(k) * ch + y) = view.at(x0 + x, top + y);
    }
    return out;
}

}  // namespace

namespace {
const char* filter_word(TextureFilter f) {
    return f == TextureFilter::Nearest ? "nearest" : f == TextureFilter::Bilinear ? "bilinear" : f == TextureFilter::Trilinear ? "trilinear" : "sampler";
}
}  // namespace

std::string FilterConfig::name() const {
    const std::string s = filter_word(filter);
    return anisotropy > 1 ? "anisotropic " + std::to_string(anisotropy) + "x (" + s + ")" : s;
}

std::string FilterConfig::file() const {
    const std::string s = filter_word(filter);
    return anisotropy > 1 ? s + "_aniso" + std::to_string(anisotropy) : s;
}

std::vector<FilterConfig> standard_filters() {
    return {{TextureFilter::Nearest, 1},   {TextureFilter::Bilinear, 1},  {TextureFilter::Trilinear, 1}, {TextureFilter::Trilinear, 2},
            {TextureFilter::Trilinear, 4}, {TextureFilter::Trilinear, 8}, {TextureFilter::Trilinear, 16}};
}

FilterSweepResult run_filter_sweep(const Scene& scene, const FilterSweepSettings& s,
                                   const std::function<void(const std::string&, int, int)>& progress) {
    using Clock = std::chrono::steady_clock;
    FilterSweepResult res;
    res.scene = std::filesystem::path(scene.source).filename().string();
    res.width = s.base.width;
    res.height = s.base.height;
    const int total = 1 + static_cast<int>(s.filters.size());
    int done = 0;
    ThreadPool pool(s.base.threads);  // one pool for every frame of the sweep

    RenderSettings g = s.base;
    g.outputs = {"position"};
    const Mask covered = coverage_mask(*render_frame(scene, g, pool).buffers.position);
    for (std::uint8_t v : covered.texels()) res.covered += v;
    const reference::RayScene rays(scene);
    const auto t0 = Clock::now();
    const ImageRGB32F truth = reference::reference_albedo(rays, resolve_camera(scene, s.base), s.base.width, s.base.height,
                                                          {s.rays_per_axis, s.base.ssao.seed}, pool);
    res.truth_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    res.truth_display = encoded(truth);
    if (progress) progress("ground truth", ++done, total);

    std::vector<ChartPoint> points;
    for (const FilterConfig& c : s.filters) {
        RenderSettings r = s.base;
        r.texture_filter = c.filter;
        r.anisotropy = c.anisotropy;
        r.outputs = {"albedo"};
        std::vector<double> times;
        FilterRow row;
        row.config = c;
        for (int run = 0; run < std::max(1, s.runs); ++run) {
            const FrameResult f = render_frame(scene, r, pool);
            times.push_back(pass_ms(f.report, {"gbuffer"}));
            if (run == 0) row.display = display_of(*f.buffers.albedo);
        }
        row.time = time_stats(times);
        row.error = compare(row.display, res.truth_display, covered);
        points.push_back({row.time.median_ms, row.error.rmse, ""});
        res.rows.push_back(std::move(row));
        if (progress) progress(c.name(), ++done, total);
    }
    for (std::size_t i : pareto_front(points)) res.rows[i].pareto = true;
    return res;
}

std::vector<std::filesystem::path> write_filter_sweep(const std::filesystem::path& dir, const FilterSweepResult& r,
                                                      const FilterSweepSettings& s) {
    io::prepare_output_directory(dir);
    std::vector<std::filesystem::path> out;
    std::string csv = "filter,anisotropy,median_ms,min_ms,max_ms,rmse,mae,bias,ssim,psnr,over_0.1,pareto\n";
    std::string table = "| filter | G-buffer ms (median) | min-max ms | RMSE | MAE | SSIM | PSNR dB | >0.1 | Pareto |\n"
                        "|---|---|---|---|---|---|---|---|---|\n";
    Chart chart;
    chart.title = "Texture filtering: albedo error against G-buffer time, " + r.scene + ", " + std::to_string(r.width) + "x" +
                  std::to_string(r.height);
    chart.x_label = "G-buffer pass, ms (median)";
    chart.y_label = "RMSE vs supersampled albedo (sRGB)";
    chart.log_y = false;
    ChartSeries filters{"filters", {}, true, false};
    for (const FilterRow& row : r.rows) {
        const ErrorMetrics& e = row.error;
        csv += row.config.file() + "," + std::to_string(row.config.anisotropy) + ",";
        for (double v : {row.time.median_ms, row.time.min_ms, row.time.max_ms}) csv += fmt("%.4f", v) + ",";
        for (double v : {e.rmse, e.mae, e.bias, e.ssim, e.psnr, e.over_threshold}) csv += fmt("%.6g", v) + ",";
        csv += row.pareto ? "1\n" : "0\n";
        table += "| " + row.config.name() + " | " + fmt("%.2f", row.time.median_ms) + " | " + fmt("%.2f", row.time.min_ms) + "-" +
                 fmt("%.2f", row.time.max_ms) + " | " + fmt("%.4f", e.rmse) + " | " + fmt("%.4f", e.mae) + " | " +
                 fmt("%.3f", e.ssim) + " | " + fmt("%.1f", e.psnr) + " | " + fmt("%.1f %%", 100.0 * e.over_threshold) + " | " +
                 (row.pareto ? "yes" : "") + " |\n";
        filters.points.push_back({row.time.median_ms, e.rmse, row.config.file()});
        io::write_png(dir / (row.config.file() + ".png"), io::view_display(row.display));
        io::write_png(dir / (row.config.file() + "_error.png"), io::view_error(row.display, r.truth_display));
        out.push_back(dir / (row.config.file() + ".png"));
        out.push_back(dir / (row.config.file() + "_error.png"));
    }
    chart.series.push_back(filters);
    io::write_text_atomically(dir / "filters.csv", csv);
    write_chart(chart, dir / "error_vs_time.svg", dir / "error_vs_time.png");
    io::write_png(dir / "truth.png", io::view_display(r.truth_display));
    // The strip: the truth, then nearest, bilinear, trilinear and the most anisotropic filter.
    std::vector<const ImageRGB32F*> strip = {&r.truth_display};
    std::string strip_names = "the truth";
    for (const FilterRow& row : r.rows)
        if (row.config.anisotropy == 1 || &row == &r.rows.back()) strip.push_back(&row.display), strip_names += ", " + row.config.name();
    io::write_png(dir / "horizon_strip.png", horizon_strip(strip, r.truth_display));
    for (const char* f : {"filters.csv", "error_vs_time.svg", "error_vs_time.png", "truth.png", "horizon_strip.png"}) out.push_back(dir / f);
    const int rays = s.rays_per_axis * s.rays_per_axis;
    std::string m = "# Texture filtering: " + r.scene + ", " + std::to_string(r.width) + "x" + std::to_string(r.height) + "\n\n";
    m += "Ground truth: each pixel's albedo averaged over " + std::to_string(s.rays_per_axis) + "x" + std::to_string(s.rays_per_axis) +
         " = " + std::to_string(rays) + " stratified rays (Embree), the texture read unfiltered at each hit (level 0), " +
         fmt("%.0f", r.truth_ms) + " ms on " + std::to_string(s.base.threads) + " thread(s). Error: the albedo buffer's sRGB values " +
         "against the truth's, over the " + std::to_string(r.covered) + " covered pixels. Times: the G-buffer pass (rasterization " +
         "and the fragment shader with its texture lookups), median of " + std::to_string(s.runs) + " runs.\n\n";
    m += "![albedo error against G-buffer time](error_vs_time.png)\n\n" + table;
    m += "\nThe same region below the horizon, top to bottom: " + strip_names + ".\n\n![the filters near the horizon](horizon_strip.png)\n";
    m += "\n| truth |";
    for (const FilterRow& row : r.rows) m += " " + row.config.name() + " |";
    m += "\n|---|";
    for (std::size_t i = 0; i < r.rows.size(); ++i) m += "---|";
    m += "\n| ![truth](truth.png) |";
    for (const FilterRow& row : r.rows) m += " ![" + row.config.name() + "](" + row.config.file() + ".png) |";
    m += "\n| |";
    for (const FilterRow& row : r.rows) m += " ![error map](" + row.config.file() + "_error.png) |";
    m += "\n";
    io::write_text_atomically(dir / "report.md", m);
    out.push_back(dir / "report.md");
    return out;
}

}  // namespace tessera::analysis
