#include "analysis/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "analysis/chart.hpp"
#include "core/thread_pool.hpp"
#include "io/atomic_file.hpp"
#include "io/buffer_views.hpp"
#include "io/image_io.hpp"
#include "pipeline/renderer.hpp"
#include "reference/path_tracer.hpp"
#include "reference/ray_scene.hpp"

namespace tessera::analysis {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

const char* kernel_name(shaders::KernelShape k) {
    return k == shaders::KernelShape::Unbiased ? "unbiased" : (k == shaders::KernelShape::Sphere ? "sphere" : "biased");
}
const char* blur_name(BlurMode b) { return b == BlurMode::None ? "none" : (b == BlurMode::Bilateral ? "bilateral" : "box4"); }

double frame_ms(const FrameReport& r) {
    double ms = 0.0;
    for (const auto& p : r.passes) ms += p.ms;
    return ms;
}

ImageRGB32F display(const ImageRGBA8& final_image) {
    ImageRGB32F out(final_image.width(), final_image.height());
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) out.at(x, y) = glm::vec3(glm::vec4(final_image.at(x, y))) / 255.0f;
    return out;
}

// The composite stage applied to path-traced radiance, so both renderers are judged on the
// same display values.
ImageRGB32F display(const ImageRGB32F& radiance, float exposure) { return display(io::tone_mapped(radiance, exposure)); }

ImageR32F channel0(const reference::AoImage& ao) {
    ImageR32F out(ao.width(), ao.height());
    for (int y = 0; y < ao.height(); ++y)
        for (int x = 0; x < ao.width(); ++x) out.at(x, y) = ao.at(x, y).x;
    return out;
}

ImageR32F ao_of(const FrameResult& f) { return f.buffers.ssao_blur ? *f.buffers.ssao_blur : *f.buffers.ssao; }

double rmse(const ImageR32F& a, const ImageR32F& b, const Mask& m) { return compare(a, b, m).rmse; }

}  // namespace

double pass_ms(const FrameReport& r, std::initializer_list<const char*> names) {
    double ms = 0.0;
    for (const auto& p : r.passes)
        for (const char* n : names)
            if (p.name == n) ms += p.ms;
    return ms;
}

std::string format_number(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

TimeStats time_stats(std::vector<double> ms) {
    TimeStats t;
    if (ms.empty()) return t;
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    t.median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    t.min_ms = ms.front();
    t.max_ms = ms.back();
    return t;
}

std::string SweepConfig::family() const {
    std::string s = method == AoMethod::Kernel ? std::string("kernel ") + kernel_name(kernel) : std::string(ao_method_name(method));
    s += noise ? ", 4x4 noise" : ", no noise";
    s += std::string(", ") + blur_name(blur);
    s += half_resolution ? ", half" : ", full";
    return s;
}

std::string SweepConfig::name() const { return family() + ", " + std::to_string(samples); }

SsaoSettings SweepConfig::apply(SsaoSettings s) const {
    s.enabled = true;
    s.method = method;
    s.kernel = kernel;
    s.samples = samples;
    s.noise = noise;
    s.half_resolution = half_resolution;
    return s;
}

std::vector<SweepConfig> standard_configs(const std::vector<int>& counts) {
    std::vector<SweepConfig> out;
    using K = shaders::KernelShape;
    for (K k : {K::Biased, K::Unbiased, K::Sphere})
        for (int n : counts) out.push_back({AoMethod::Kernel, k, n, true, BlurMode::Box4, false});
    for (AoMethod m : {AoMethod::Gtao, AoMethod::RayMarch})
        for (int n : counts) out.push_back({m, K::Biased, n, true, BlurMode::Box4, false});
    // The ray march at half resolution too: a quarter of the rays' cost, for more of them.
    for (int n : counts) out.push_back({AoMethod::RayMarch, K::Biased, n, true, BlurMode::Box4, true});
    // The variants, at the default sample count and at the largest (or the two middle) counts.
    std::vector<int> variant_counts;
    for (int n : {16, 64})
        if (std::find(counts.begin(), counts.end(), n) != counts.end()) variant_counts.push_back(n);
    if (variant_counts.empty() && !counts.empty()) variant_counts.push_back(counts.front());
    for (int n : variant_counts) {
        out.push_back({AoMethod::Kernel, K::Biased, n, false, BlurMode::Box4, false});
        out.push_back({AoMethod::Kernel, K::Biased, n, true, BlurMode::None, false});
        out.push_back({AoMethod::Kernel, K::Biased, n, true, BlurMode::Bilateral, false});
        out.push_back({AoMethod::Kernel, K::Biased, n, true, BlurMode::Box4, true});
        // The ray march's blur variants too: where the truth has detail at the pixel (a normal
        // map's), the box blur's 4x4 average is an error of its own.
        out.push_back({AoMethod::RayMarch, K::Biased, n, true, BlurMode::None, false});
        out.push_back({AoMethod::RayMarch, K::Biased, n, true, BlurMode::Bilateral, false});
    }
    return out;
}

FrontComparison compare_fronts(const std::vector<SweepRow>& rows, AoMethod method, AoMethod other) {
    // The best configuration of method m among those that fit budget t (nullptr: none does).
    auto best_within = [&](AoMethod m, double t) {
        const SweepRow* best = nullptr;
        for (const SweepRow& row : rows)
            if (row.config.method == m && row.time.median_ms <= t && (!best || row.all.rmse < best->all.rmse)) best = &row;
        return best;
    };
    std::vector<double> budgets;
    for (const SweepRow& row : rows) budgets.push_back(row.time.median_ms);
    std::sort(budgets.begin(), budgets.end());
    FrontComparison c;
    for (double t : budgets) {
        const SweepRow* theirs = best_within(other, t);
        if (!theirs) continue;
        const SweepRow* ours = best_within(method, t);
        if (ours && ours->all.rmse < theirs->all.rmse) continue;
        c.below_everywhere = false;
        c.budget_ms = t;
        c.other_best = theirs->config.name(), c.other_best_rmse = theirs->all.rmse;
        if (ours) c.best = ours->config.name(), c.best_rmse = ours->all.rmse;
        break;
    }
    return c;
}

std::vector<DeferredVariant> deferred_variants() {
    std::vector<DeferredVariant> v(3);
    v[0].name = "deferred, AO on ambient", v[0].image = "deferred_final.png", v[0].error_map = "final_error.png";
    v[1].name = "deferred, AO on all (lecture)", v[1].image = "deferred_final_ao_all.png", v[1].error_map = "final_error_ao_all.png";
    v[1].ao_apply = shaders::AoApply::All;
    v[2].name = "deferred, no SSAO", v[2].image = "deferred_final_no_ssao.png", v[2].error_map = "final_error_no_ssao.png";
    v[2].ssao = false;
    return v;
}

SweepResult run_sweep(const Scene& scene, const SweepSettings& s, const SweepProgress& progress) {
    SweepResult res;
    res.scene = std::filesystem::path(scene.source).filename().string();
    res.width = s.base.width;
    res.height = s.base.height;
    const int total = 1 + static_cast<int>(s.configs.size()) +
                      (s.whole_image ? 1 + static_cast<int>(deferred_variants().size() + s.path_spp.size()) : 0);
    int done = 0;
    auto step = [&](const std::string& what) {
        if (progress) progress(what, ++done, total);
    };

    // The ground truth, once: ray-traced AO from the G-buffer's surface points.
    RenderSettings g = s.base;
    g.ssao.enabled = false;
    g.outputs = {"position", "normal"};
    ThreadPool pool(s.base.threads);  // one pool for every frame of the sweep
    FrameResult gbuffer = render_frame(scene, g, pool);
    res.position = *gbuffer.buffers.position;
    const FrameCamera camera = resolve_camera(scene, s.base);
    const reference::RayScene rays(scene);
    reference::ReferenceAoSettings ref{s.reference_rays, s.base.ssao.radius, s.weighting, s.base.ssao.seed};
    auto t0 = Clock::now();
    res.ground_truth = reference::reference_ao(rays, res.position, *gbuffer.buffers.normal, camera, ref, pool);
    res.ground_truth_ms = ms_since(t0);
    // The other estimand too: which of the two a method approximates is part of the lesson.
    reference::ReferenceAoSettings other = ref;
    other.weighting = s.weighting == reference::AoWeighting::Cosine ? reference::AoWeighting::Uniform : reference::AoWeighting::Cosine;
    res.other_ground_truth = reference::reference_ao(rays, res.position, *gbuffer.buffers.normal, camera, other, pool);
    // And what a depth buffer could know of the same estimand: where the bias splits.
    const ImageR32F truth = channel0(res.ground_truth), other_truth = channel0(res.other_ground_truth),
                    visible_truth = channel0(reference::reference_ao(rays, res.position, *gbuffer.buffers.normal, camera, ref,
                                                                     pool, reference::AoOccluders::Visible));
    const Mask covered = coverage_mask(res.position), edges = depth_edge_mask(res.position);
    const ErrorMetrics blindness = compare(visible_truth, truth, covered);
    res.blindness_rmse = blindness.rmse;
    res.blindness_bias = blindness.bias;
    for (std::uint8_t v : covered.texels()) res.covered += v;
    for (std::uint8_t v : edges.texels()) res.edge_pixels += v;
    step("ground truth");

    std::map<std::string, ImageR32F> converged;
    for (const SweepConfig& c : s.configs) {
        RenderSettings r = s.base;
        r.ssao = c.apply(s.base.ssao);
        r.blur = c.blur;
        r.outputs = {c.blur == BlurMode::None ? "ssao" : "ssao_blur"};
        std::vector<double> times;
        ImageR32F ao;
        for (int run = 0; run < std::max(1, s.runs); ++run) {
            const FrameResult f = render_frame(scene, r, pool);
            times.push_back(pass_ms(f.report, {"ssao_kernel", "ssao", "blur"}));
            if (run == 0) ao = ao_of(f);
        }
        auto it = converged.find(c.family());
        if (it == converged.end()) {
            RenderSettings rc = r;
            rc.ssao.samples = s.converged_samples;
            it = converged.emplace(c.family(), ao_of(render_frame(scene, rc, pool))).first;
        }
        SweepRow row;
        row.config = c;
        row.time = time_stats(times);
        row.all = compare(ao, truth, covered);
        row.edges = compare(ao, truth, edges);
        row.bias_rmse = rmse(it->second, truth, covered);
        row.mismatch_rmse = rmse(it->second, visible_truth, covered);
        row.variance_rmse = rmse(ao, it->second, covered);
        row.other_weighting_rmse = rmse(ao, other_truth, covered);
        res.rows.push_back(row);
        step(c.name());
    }
    std::vector<ChartPoint> pts;
    for (const SweepRow& r : res.rows) pts.push_back({r.time.median_ms, r.all.rmse, ""});
    for (std::size_t i : pareto_front(pts)) res.rows[i].pareto = true;

    if (!s.whole_image) return res;
    // The whole image: the deferred frame against a path tracer lit by the same lights and by
    // a sky whose radiance is the ambient term (what ambient x AO stands for).
    res.has_whole_image = true;
    WholeImage& w = res.whole;
    w.gltf_brdf = scene.uses_metallic_roughness();  // the path tracer's rule (reference/path_tracer.hpp)
    w.deferred = deferred_variants();
    for (DeferredVariant& v : w.deferred) {
        RenderSettings d = s.base;
        d.ssao.enabled = v.ssao && s.base.ssao.enabled;
        d.ao_apply = v.ao_apply;
        d.outputs = {"final"};
        std::vector<double> times;
        for (int run = 0; run < std::max(1, s.runs); ++run) {
            const FrameResult f = render_frame(scene, d, pool);
            times.push_back(frame_ms(f.report));
            if (run == 0) v.display = display(*f.buffers.final);
        }
        v.time = time_stats(times);
        step(v.name);
    }
    reference::PathTraceSettings pt;
    pt.lights = reference::PathLights::Punctual;
    pt.environment = s.base.ambient;
    // The reference as the mean of two independent halves: their difference measures the
    // reference's own noise, the floor under every error measured against it.
    pt.spp = std::max(1, s.path_reference_spp / 2);
    t0 = Clock::now();
    pt.seed = 1;
    const ImageRGB32F half_a = reference::path_trace(rays, camera, s.base.width, s.base.height, pt, pool);
    pt.seed = 3;
    const ImageRGB32F half_b = reference::path_trace(rays, camera, s.base.width, s.base.height, pt, pool);
    w.path_reference_ms = ms_since(t0);
    w.path_radiance = ImageRGB32F(s.base.width, s.base.height);
    for (std::size_t i = 0; i < half_a.texels().size(); ++i)
        w.path_radiance.data()[i] = 0.5f * (half_a.texels()[i] + half_b.texels()[i]);
    w.path_display = display(w.path_radiance, s.base.exposure);
    w.path_reference_noise = 0.5 * compare(display(half_a, s.base.exposure), display(half_b, s.base.exposure), covered).rmse;
    for (DeferredVariant& v : w.deferred) v.vs_path = compare(v.display, w.path_display, covered);
    step("path-traced reference");
    for (int spp : s.path_spp) {
        pt.spp = spp;
        pt.seed = 2;  // independent of the reference's paths
        t0 = Clock::now();
        const ImageRGB32F img = reference::path_trace(rays, camera, s.base.width, s.base.height, pt, pool);
        const double ms = ms_since(t0);
        w.path.push_back({spp, ms, compare(display(img, s.base.exposure), w.path_display, covered).rmse});
        step("path tracer, " + std::to_string(spp) + " spp");
    }
    return res;
}

}  // namespace tessera::analysis
