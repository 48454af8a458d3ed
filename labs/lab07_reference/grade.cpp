// Lab 7 grader: the ray-traced AO reference, and SSAO's error against it.
#include <cmath>

#include <glm/geometric.hpp>

#include "../common/lab_inputs.hpp"
#include "analysis/metrics.hpp"
#include "core/thread_pool.hpp"
#include "reference/ao_estimator.hpp"
#include "reference/reference_ao.hpp"
#include "scene/analytic_scenes.hpp"

using namespace tessera;
using lab::format;

int main(int argc, char** argv) {
    lab::Grader g("lab07_reference", "the ray-traced reference and error against run time", argc, argv);

    g.check(2, "cosine-weighted directions: unit length, above the surface, mean cos(theta) = 2/3", []() -> std::string {
        Pcg32 rng(1);
        double mean_z = 0.0, mean_x = 0.0, mean_z2 = 0.0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            const glm::vec3 d = reference::cosine_hemisphere(rng.next_float(), rng.next_float());
            if (std::fabs(glm::length(d) - 1.0f) > 1e-4f) return format("a direction of length %.4f", glm::length(d));
            if (d.z < 0.0f) return "a direction below the surface (z < 0)";
            mean_z += d.z, mean_x += d.x, mean_z2 += d.z * d.z;
        }
        mean_z /= n, mean_x /= n, mean_z2 /= n;
        if (std::fabs(mean_z - 2.0 / 3.0) > 0.005) {
            const std::string evidence = format("mean cos(theta) is %.3f; with pdf cos/pi it is 2/3", mean_z);
            if (std::fabs(mean_z - 0.5) < 0.01)
                return lab::mistake("uniform-for-cosine", "the cosine-weighted directions are uniform ones",
                                    evidence + ", and 1/2 is the uniform hemisphere's: lift a uniform point of the disc, do not draw z");
            if (std::fabs(mean_z - 0.7854) < 0.01)
                return lab::mistake("malley-no-sqrt", "the point on the disc is not uniform: its radius is u1, not sqrt(u1)",
                                    evidence + ", pi/4 is what r = u1 gives: the disc's area grows as r^2, so r = sqrt(u1) spreads "
                                               "points evenly");
            return evidence;
        }
        if (std::fabs(mean_x) > 0.01) return format("mean x is %.3f, not 0: the azimuth is not uniform", mean_x);
        return std::fabs(mean_z2 - 0.5) < 0.005 ? "" : format("mean cos^2 is %.3f, expected 1/2", mean_z2);
    });
    g.check(1, "uniform directions: mean cos(theta) = 1/2", []() -> std::string {
        Pcg32 rng(2);
        double mean_z = 0.0;
        for (int i = 0; i < 200000; ++i) mean_z += reference::uniform_hemisphere(rng.next_float(), rng.next_float()).z;
        mean_z /= 200000.0;
        return std::fabs(mean_z - 0.5) < 0.005 ? "" : format("mean cos(theta) is %.3f; uniform over the hemisphere gives 1/2", mean_z);
    });

    const Scene corner = test::floor_and_wall();
    const reference::RayScene rays(corner);
    g.check(1, "an open point is unoccluded, with zero standard error", [&]() -> std::string {
        Pcg32 rng(3);
        const auto e = reference::estimate_ao(rays, {5.0f, 1e-4f, 0.0f}, {0, 1, 0}, {0, 1, 0}, {256, 0.5f, reference::AoWeighting::Cosine, 1}, rng);
        if (e.ao == 1.0f && e.stderr_ == 0.0f) return "";
        const std::string evidence = format("AO %.3f, standard error %.3f, 5 m from the wall with radius 0.5", e.ao, e.stderr_);
        // With many rays the open point's AO tells which rule broke.
        const float ao = reference::estimate_ao(rays, {5.0f, 1e-4f, 0.0f}, {0, 1, 0}, {0, 1, 0}, {4096, 0.5f, reference::AoWeighting::Cosine, 1}, rng).ao;
        if (ao == 0.0f)
            return lab::mistake("ao-inverted", "the share of blocked rays is returned, not of open ones", evidence + ": AO = open / N, 1 where nothing is near");
        if (std::fabs(ao - 2.0f / 3.0f) < 0.03f)
            return lab::mistake("pdf-weight-twice", "each ray is weighed by its cosine although the directions are already cosine-distributed",
                                evidence + format(" (%.3f with 4096 rays: the mean cosine, 2/3): with pdf cos/pi the cosine cancels, "
                                                  "and AO is the share of open rays", ao));
        if (std::fabs(ao - 0.5f) < 0.03f)
            return lab::mistake("hemisphere-not-oriented", "the directions are not turned onto the normal",
                                evidence + format(" (%.3f with 4096 rays): half the hemisphere about +Z goes into the floor, whose "
                                                  "normal is +Y; Frame(shading_normal).to_world() turns them", ao));
        return evidence;
    });
    g.check(4, "a floor meeting a wall matches the closed form within 3 standard errors", [&]() -> std::string {
        Pcg32 rng(4);
        const float radius = 0.5f;
        int within = 0, n = 0;
        double z_sum = 0.0;
        for (int i = 0; i < 300; ++i) {
            const float d = 0.6f * radius * static_cast<float>(i) / 100.0f;  // 0 .. 1.8 R
            const auto e = reference::estimate_ao(rays, {d, 1e-4f, 0.0f}, {0, 1, 0}, {0, 1, 0}, {256, radius, reference::AoWeighting::Cosine, 1}, rng);
            const double want = test::floor_wall_ao(d, radius), sigma = std::sqrt(want * (1.0 - want) / 256.0);
            ++n;
            if (sigma == 0.0) {
                if (e.ao != 1.0f) return format("at %.3f m from the wall (beyond the radius) AO is %.3f, expected 1", d, e.ao);
                ++within;
                continue;
            }
            z_sum += (e.ao - want) / sigma;
            within += std::fabs(e.ao - want) <= 3.0 * sigma + 1e-6;
            // Relative to the error itself: N and N - 1 differ by 0.2 % at N = 256.
            const double want_se = std::sqrt(e.ao * (1.0 - e.ao) / 255.0), tolerance = 5e-4 * want_se + 1e-7;
            if (std::fabs(e.stderr_ - want_se) > tolerance && std::fabs(e.stderr_ - std::sqrt(e.ao * (1.0 - e.ao) / 256.0)) < tolerance)
                return lab::mistake("stderr-n", "the standard error divides by N, not N - 1",
                                    format("at %.3f m: %.5f = sqrt(AO (1 - AO) / N); the sample variance of N Bernoulli trials divides "
                                           "by N - 1 (Bessel), %.5f", d, e.stderr_, std::sqrt(e.ao * (1.0 - e.ao) / 255.0)));
            if (std::fabs(e.stderr_ - want_se) > tolerance)
                return format("at %.3f m: standard error %.4f, expected sqrt(AO (1 - AO) / (N - 1)) = %.4f", d, e.stderr_,
                              std::sqrt(e.ao * (1.0 - e.ao) / 255.0));
        }
        if (within < n * 97 / 100) return format("only %d of %d points within 3 standard errors of 1 - (acos(a) - a sqrt(1 - a^2)) / pi", within, n);
        return std::fabs(z_sum / n) < 0.2 ? "" : format("mean z-score %.2f: the estimate is biased", z_sum / n);
    });
    g.check(1, "obscurance (uniform weighting) reads darker than AO in a corner", [&]() -> std::string {
        Pcg32 rng(5);
        const auto c = reference::estimate_ao(rays, {0.1f, 1e-4f, 0.0f}, {0, 1, 0}, {0, 1, 0}, {4096, 0.5f, reference::AoWeighting::Cosine, 1}, rng);
        const auto u = reference::estimate_ao(rays, {0.1f, 1e-4f, 0.0f}, {0, 1, 0}, {0, 1, 0}, {4096, 0.5f, reference::AoWeighting::Uniform, 1}, rng);
        return u.ao < c.ao - 0.02f ? "" : format("10 cm from the wall: uniform %.3f, cosine %.3f; grazing directions hit the wall more often", u.ao, c.ao);
    });

    // The Cornell box: the student's ground truth from the reference G-buffer, then the SSAO
    // images (4, 16 and 64 samples, reference SSAO) measured against it.
    const ImageRGBA32F position = lab::to_rgba32f(g.input("position", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.position); }));
    const ImageRGB32F normal = lab::to_rgb32f(g.input("normal", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.normal); }));
    const Scene cornell = make_cornell_box();
    const reference::RayScene cornell_rays(cornell);
    ThreadPool pool(2);
    const reference::AoImage truth = reference::reference_ao(cornell_rays, position, normal, resolve_camera(cornell, lab::cornell_settings()),
                                                             {256, 0.1f, reference::AoWeighting::Cosine, 1}, pool);
    ImageRGB32F truth_rgb(truth.width(), truth.height());
    for (int y = 0; y < truth.height(); ++y)
        for (int x = 0; x < truth.width(); ++x) truth_rgb.at(x, y) = glm::vec3(truth.at(x, y), 0.0f);
    g.compare(3, "Cornell box: ground-truth AO (and its standard error) equals the reference", lab::to_float_image(truth_rgb), "ground_truth",
              0.02f, 0.01f);
    const analysis::Mask covered = analysis::coverage_mask(position);
    ImageR32F truth_ao(truth.width(), truth.height());
    for (int y = 0; y < truth.height(); ++y)
        for (int x = 0; x < truth.width(); ++x) truth_ao.at(x, y) = truth.at(x, y).x;
    std::printf("  SSAO against your ground truth (Cornell box, 96x72):\n    samples    RMSE    bias\n");
    for (int samples : {4, 16, 64}) {
        const ImageR32F ssao = lab::to_r32f(g.input("ssao" + std::to_string(samples), [samples] {
            RenderSettings s = lab::cornell_settings();
            s.ssao.samples = samples;
            s.outputs = {"ssao_blur"};
            return lab::to_float_image(*render_frame(make_cornell_box(), s).buffers.ssao_blur);
        }));
        const analysis::ErrorMetrics m = analysis::compare(ssao, truth_ao, covered);
        std::printf("    %7d  %.4f  %+.4f\n", samples, m.rmse, m.bias);
    }
    return g.finish();
}
