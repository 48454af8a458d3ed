#include "analysis/growth.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/pass_timing.hpp"
#include "analysis/sweep.hpp"
#include "scene/scene_source.hpp"

namespace tessera::analysis {
namespace {

// One point: the medians of every stage the study has seen, in its order (0 where a stage did
// not run), the stages being learnt from the first point.
GrowthPoint measure(GrowthStudy& g, const Scene& scene, const RenderSettings& s, ThreadPool& pool, int frames, int warmup,
                    std::string label, double pixels) {
    const PassTimes t = time_passes(scene, s, pool, frames, warmup);
    if (g.stages.empty()) {
        g.stages = t.stages;
        g.stages.push_back("frame");
    }
    GrowthPoint p;
    p.label = std::move(label);
    p.work = pixels > 0.0 ? pixels : static_cast<double>(t.triangles);
    for (const std::string& stage : g.stages) {
        const auto it = t.ms.find(stage);
        p.median_ms.push_back(stage == "frame" ? time_stats(t.frame_ms).median_ms : it == t.ms.end() ? 0.0 : time_stats(it->second).median_ms);
    }
    return p;
}

std::vector<double> column(const GrowthStudy& g, std::size_t stage, bool work) {
    std::vector<double> v;
    for (const GrowthPoint& p : g.points) v.push_back(work ? p.work : p.median_ms[stage]);
    return v;
}

std::string printed(const char* format, double v) { return format_number(format, v); }

}  // namespace

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    LinearFit f;
    const auto n = static_cast<double>(x.size());
    if (x.size() < 2 || x.size() != y.size()) return f;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (sxx == 0.0) return f;
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    f.r2 = syy == 0.0 ? 1.0 : (sxy * sxy) / (sxx * syy);
    return f;
}

double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
        if (x[i] > 0.0 && y[i] > 0.0) lx.push_back(std::log(x[i])), ly.push_back(std::log(y[i]));
    return fit_line(lx, ly).slope;
}

GrowthStudy measure_triangle_growth(const GrowthSettings& s, ThreadPool& pool, const std::function<void(const std::string&)>& progress) {
    GrowthStudy g;
    g.work = "triangles";
    for (const int n : s.grids) {
        const std::string name = "spheres_grid:" + std::to_string(n);
        if (progress) progress(name);
        const Scene scene = load_scene(name);
        g.points.push_back(measure(g, scene, s.base, pool, s.frames, s.warmup, name, 0.0));
    }
    return g;
}

GrowthStudy measure_pixel_growth(const GrowthSettings& s, ThreadPool& pool, const std::function<void(const std::string&)>& progress) {
    GrowthStudy g;
    g.work = "pixels";
    const Scene scene = load_scene(s.pixel_scene);
    for (const auto& [w, h] : s.sizes) {
        const std::string label = std::to_string(w) + "x" + std::to_string(h);
        if (progress) progress(s.pixel_scene + " " + label);
        RenderSettings r = s.base;
        r.width = w, r.height = h;
        g.points.push_back(measure(g, scene, r, pool, s.frames, s.warmup, label, static_cast<double>(w) * h));
    }
    return g;
}

std::string growth_csv(const GrowthStudy& g) {
    std::ostringstream out;
    out << "point," << g.work;
    for (const std::string& stage : g.stages) out << "," << stage << "_ms";
    out << "\n";
    for (const GrowthPoint& p : g.points) {
        out << p.label << "," << printed("%.0f", p.work);
        for (const double ms : p.median_ms) out << "," << printed("%.3f", ms);
        out << "\n";
    }
    return out.str();
}

std::string growth_markdown(const GrowthStudy& g) {
    std::ostringstream out;
    out << "| " << (g.work == "triangles" ? "scene | triangles" : "size | pixels");
    for (const std::string& stage : g.stages) out << " | " << stage << " ms";
    out << " |\n|---|---";
    for (std::size_t i = 0; i < g.stages.size(); ++i) out << "|---";
    out << "|\n";
    for (const GrowthPoint& p : g.points) {
        out << "| " << p.label << " | " << printed("%.0f", p.work);
        for (const double ms : p.median_ms) out << " | " << printed("%.2f", ms);
        out << " |\n";
    }
    // The last decade of work: the points within 10x of the largest, where fixed costs weigh least.
    const double top = g.points.empty() ? 0.0 : g.points.back().work;
    const char* per = g.work == "triangles" ? "ns per triangle" : "ns per pixel";
    out << "\n| stage | fixed ms | " << per << " | R² of the line | exponent over the last decade |\n|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < g.stages.size(); ++k) {
        const LinearFit f = fit_line(column(g, k, true), column(g, k, false));
        std::vector<double> x, y;
        for (const GrowthPoint& p : g.points)
            if (p.work * 10.0 >= top) x.push_back(p.work), y.push_back(p.median_ms[k]);
        out << "| " << g.stages[k] << " | " << printed("%.2f", f.intercept) << " | " << printed("%.2f", f.slope * 1e6) << " | "
            << printed("%.4f", f.r2) << " | " << (x.size() >= 2 ? printed("%.2f", power_law_exponent(x, y)) : "—") << " |\n";
    }
    return out.str();
}

Chart growth_chart(const GrowthStudy& g) {
    Chart c;
    c.title = g.work == "triangles" ? "Time against triangles (spheres_grid:N)" : "Time against pixels";
    c.x_label = g.work;
    c.y_label = "median ms";
    for (std::size_t k = 0; k < g.stages.size(); ++k) {
        ChartSeries s;
        s.name = g.stages[k];
        s.connect = true;
        s.emphasis = g.stages[k] == "frame";
        for (const GrowthPoint& p : g.points)
            if (p.median_ms[k] > 0.0) s.points.push_back({p.work, p.median_ms[k], ""});
        c.series.push_back(std::move(s));
    }
    return c;
}

}  // namespace tessera::analysis
