// Lab 3 grader: the SSAO shader (TBN, sample loop, projection, depth compare, range check).
#include <cmath>
#include <cstring>
#include <functional>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "../common/lab_inputs.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"
#include "simd/dispatch.hpp"

using namespace tessera;
using lab::format;

namespace {

std::vector<glm::vec3> to_vectors(const lab::FloatImage& f) {
    std::vector<glm::vec3> v;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) v.emplace_back(f.at(x, y, 0), f.at(x, y, 1), f.at(x, y, 2));
    return v;
}

lab::FloatImage vectors_image(const std::vector<glm::vec3>& v) {
    ImageRGB32F img(static_cast<int>(v.size()), 1);
    for (std::size_t i = 0; i < v.size(); ++i) img.data()[i] = v[i];
    return lab::to_float_image(img);
}

std::string orthonormal(const glm::mat3& m, const glm::vec3& n) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(m[i].x) || !std::isfinite(m[i].y) || !std::isfinite(m[i].z)) return format("column %d is not finite", i);
        if (std::fabs(glm::length(m[i]) - 1.0f) > 1e-3f)
            return i == 0 ? lab::mistake("tangent-not-normalised", "the tangent is not normalised after Gram-Schmidt",
                                         format("it has length %.4f, and the kernel is squashed along it", glm::length(m[0])))
                          : format("column %d has length %.4f, not 1", i, glm::length(m[i]));
        for (int j = i + 1; j < 3; ++j)
            if (std::fabs(glm::dot(m[i], m[j])) > 1e-3f) return format("columns %d and %d are not perpendicular (dot %.4f)", i, j, glm::dot(m[i], m[j]));
    }
    return glm::length(m[2] - n) < 1e-4f ? "" : "the third column is not the normal";
}

// A G-buffer made of surfaces the grader knows exactly: for each pixel, the view-space point
// where its centre's ray meets the plane through `through` with normal `n` that `plane(x, y)`
// picks; AO can then be predicted without running any solution.
struct Probe {
    ImageRGBA32F position;
    ImageRGB32F normal;
    ImageR32F depth;
    shaders::SsaoInputs inputs() const { return {position, normal, depth}; }
};
struct Plane {
    glm::vec3 through, n;
};
Probe probe(int w, int h, const glm::mat4& proj, const std::function<Plane(int, int)>& plane) {
    Probe p{ImageRGBA32F(w, h), ImageRGB32F(w, h), ImageR32F(w, h)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Row 0 is the top of the image: NDC y = +1.
            const float ndc_x = (x + 0.5f) / (0.5f * w) - 1.0f, ndc_y = 1.0f - (y + 0.5f) / (0.5f * h);
            const glm::vec3 ray(ndc_x / proj[0][0], ndc_y / proj[1][1], -1.0f);
            const Plane s = plane(x, y);
            const float t = glm::dot(s.n, s.through) / glm::dot(s.n, ray);
            p.position.at(x, y) = glm::vec4(ray * t, 1.0f);
            p.normal.at(x, y) = s.n;
        }
    p.depth = shaders::view_depth_of(p.position);
    return p;
}

// The mean AO over the pixels `where` picks.
float mean_ao(const Probe& p, const shaders::SsaoUniforms& u, const std::function<bool(int, int)>& where) {
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < p.position.height(); ++y)
        for (int x = 0; x < p.position.width(); ++x)
            if (where(x, y)) sum += shaders::ssao_at(x, y, p.inputs(), u), ++n;
    return n ? static_cast<float>(sum / n) : 1.0f;
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab03_ssao", "the SSAO shader", argc, argv);
    Pcg32 rng(3);
    auto random_unit = [&] {
        glm::vec3 v(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f);
        return glm::length(v) > 1e-3f ? glm::normalize(v) : glm::vec3(0, 0, 1);
    };

    g.check(2, "the TBN is orthonormal, with the normal as its third column", [&]() -> std::string {
        for (int i = 0; i < 500; ++i) {
            const glm::vec3 n = random_unit(), noise(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, 0.0f);
            const std::string e = orthonormal(shaders::ssao_tbn(n, noise), n);
            if (!e.empty()) return format("normal (%.2f, %.2f, %.2f), noise (%.2f, %.2f, 0): ", n.x, n.y, n.z, noise.x, noise.y) + e;
        }
        return "";
    });
    g.check(2, "the tangent is the noise vector made perpendicular to the normal (Gram-Schmidt)", [&]() -> std::string {
        for (int i = 0; i < 200; ++i) {
            const glm::vec3 n = random_unit(), noise(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, 0.0f);
            const glm::vec3 t = shaders::ssao_tbn(n, noise)[0];
            const glm::vec3 want = noise - n * glm::dot(noise, n);
            if (glm::length(want) < 1e-2f) continue;
            if (glm::dot(t, glm::normalize(want)) < 0.999f) return "the tangent is not normalize(noise - n (noise . n))";
        }
        return "";
    });
    g.check(2, "a noise vector parallel to the normal still gives a basis (no NaN)", [&]() -> std::string {
        for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)}) {
            const std::string e = orthonormal(shaders::ssao_tbn(n, n * 0.7f), n);
            if (!e.empty()) return format("noise parallel to normal (%g, %g, %g): ", n.x, n.y, n.z) + e;
        }
        return "";
    });

    const auto kernel = to_vectors(g.input("kernel16", [] { return vectors_image(shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 1)); }));
    const auto noise_v = to_vectors(g.input("noise", [] {
        const auto n = shaders::make_ssao_noise(16, 1);
        return vectors_image(std::vector<glm::vec3>(n.begin(), n.end()));
    }));
    shaders::NoiseTexture noise{};
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = noise_v[i];
    shaders::SsaoUniforms u;
    u.kernel = &kernel;
    u.noise = &noise;
    u.radius = 0.1f;
    u.bias = 0.0025f;

    const glm::mat4 proj = glm::perspective(0.8f, 64.0f / 48.0f, 0.1f, 100.0f);
    shaders::SsaoUniforms uu = u;
    uu.projection = proj;
    // The probes' pixels are 3.5 cm at 2 m: a radius of some pixels lets a sample reach across.
    shaders::SsaoUniforms wide = uu;
    wide.radius = 0.4f;
    const auto everywhere = [](int, int) { return true; };
    const Probe open = probe(64, 48, proj, [](int, int) { return Plane{{0, 0, -2}, {0, 0, 1}}; });
    g.check(2, "an open plane facing the camera is unoccluded (AO = 1)", [&]() -> std::string {
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const float ao = shaders::ssao_at(x, y, open.inputs(), uu);
                if (std::fabs(ao - 1.0f) <= 1e-4f) continue;
                const std::string where = format("AO is %.3f at pixel (%d, %d) of an open plane; nothing occludes it", ao, x, y);
                if (mean_ao(open, uu, everywhere) < 0.02f)
                    return lab::mistake("not-inverted", "the occlusion is returned, not inverted: AO = 1 - occlusion / N", where);
                // A surface occluding itself more as the bias grows: the bias moves the test the wrong way.
                shaders::SsaoUniforms no_bias = uu, more_bias = uu;
                no_bias.bias = 0.0f, more_bias.bias = 4.0f * uu.bias;
                if (mean_ao(open, more_bias, everywhere) < mean_ao(open, uu, everywhere) && mean_ao(open, no_bias, everywhere) > 0.999f)
                    return lab::mistake("bias-sign", "the bias has the wrong sign: a larger bias makes the surface occlude itself more",
                                        where + "; occluded must mean the depth buffer's surface is in front of the sample by more than the bias");
                return where;
            }
        return "";
    });
    g.check(2, "a wall 3 m behind an object is not darkened around its silhouette (the range check)", [&]() -> std::string {
        // The wall at z = -4 everywhere but a square 3 m in front of it, in the middle.
        const auto in_square = [](int x, int y) { return x >= 24 && x < 40 && y >= 16 && y < 32; };
        const Probe p = probe(64, 48, proj, [&](int x, int y) { return Plane{{0, 0, in_square(x, y) ? -1.0f : -4.0f}, {0, 0, 1}}; });
        const auto rim = [&](int x, int y) { return !in_square(x, y) && x >= 22 && x < 42 && y >= 14 && y < 34; };
        const float ao = mean_ao(p, wide, rim);
        if (ao > 0.97f) return "";
        // Only the rim darkened, the rest of the wall open: the far square is what occludes it.
        const float away = mean_ao(p, wide, [&](int x, int) { return x < 16 || x >= 48; });
        if (away < 0.99f) return format("the wall averages AO %.3f around the square and %.3f away from it: it should be open everywhere", ao, away);
        return lab::mistake("no-range-check", "occluders far behind P still count: the range check is missing",
                            format("the wall's pixels around the square average AO %.3f; the square is 3 m away, 7.5 times the radius, "
                                   "so smoothstep(0, 1, radius / |P.z - depth|) should leave them open", ao));
    });
    g.check(2, "a step darkens the lower surface beside it, on the right side (row 0 is the top: NDC y = +1)", [&]() -> std::string {
        // Two planes facing the camera, the nearer one 5 cm in front, split along the middle row
        // (near above) or the middle column (near to the left): the far plane darkens in a strip
        // beside the step and is open farther away.
        const Probe rows = probe(64, 48, proj, [](int, int y) { return Plane{{0, 0, y < 24 ? -1.95f : -2.0f}, {0, 0, 1}}; });
        const Probe cols = probe(64, 48, proj, [](int x, int) { return Plane{{0, 0, x < 32 ? -1.95f : -2.0f}, {0, 0, 1}}; });
        const float below = mean_ao(rows, wide, [](int, int y) { return y == 24 || y == 25; });
        const float far_below = mean_ao(rows, wide, [](int, int y) { return y >= 32; });
        const float right = mean_ao(cols, wide, [](int x, int) { return x == 32 || x == 33; });
        const float far_right = mean_ao(cols, wide, [](int x, int) { return x >= 40; });
        const bool rows_ok = below < 0.95f && far_below > 0.98f, cols_ok = right < 0.95f && far_right > 0.98f;
        if (rows_ok && cols_ok) return "";
        const std::string evidence = format("below a horizontal step: AO %.3f beside it, %.3f far from it; right of a vertical step: "
                                            "%.3f beside it, %.3f far from it (expected < 0.95 beside, > 0.98 far)",
                                            below, far_below, right, far_right);
        if (cols_ok && far_below < 0.98f)
            return lab::mistake("y-flipped", "rows read upside down: NDC y = +1 is row 0, the top of the image", evidence);
        return evidence;
    });
    g.check(2, "an open plane seen at 60 degrees is not darkened by itself (the kernel follows the normal)", [&]() -> std::string {
        const glm::vec3 n(std::sin(1.047f), 0.0f, std::cos(1.047f));
        const Probe p = probe(64, 48, proj, [&](int, int) { return Plane{{0, 0, -2}, n}; });
        const float ao = mean_ao(p, wide, everywhere);
        if (ao > 0.9f) return "";
        const std::string evidence = format("its AO averages %.3f", ao);
        // Facing the camera the same plane is open: the samples do not turn with the normal.
        if (mean_ao(open, wide, everywhere) > 0.999f)
            return lab::mistake("kernel-not-oriented", "the kernel is not turned onto the normal: samples go into a tilted surface",
                                evidence + ", yet facing the camera it is open; the TBN must take the kernel's +Z to the normal");
        return evidence;
    });

    const ImageRGBA32F position = lab::to_rgba32f(g.input("position", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.position); }));
    const ImageRGB32F normal = lab::to_rgb32f(g.input("normal", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.normal); }));
    u.projection = resolve_camera(make_cornell_box(), lab::cornell_settings()).projection;
    const ImageR32F depth = shaders::view_depth_of(position);
    const shaders::SsaoInputs in{position, normal, depth};
    ImageR32F ao(position.width(), position.height(), 1.0f);
    for (int y = 0; y < ao.height(); ++y)
        for (int x = 0; x < ao.width(); ++x) ao.at(x, y) = shaders::ssao_at(x, y, in, u);
    // What `tessera render` runs: the same file on the CPU's widest lanes.
    const std::optional<simd::Isa> widest = simd::available_isas().front();
    ImageR32F ao_lanes(position.width(), position.height(), -1.0f);
    simd::with_lane_type(widest, [&]<class Float>() {
        shaders::ssao_block<Float>({0, ao.width(), 0, ao.height(), 1}, in, u, ao_lanes, nullptr);
    });

    g.check(1, "background pixels get AO = 1, and no pixel is NaN", [&]() -> std::string {
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x) {
                if (!std::isfinite(ao.at(x, y))) return format("AO at pixel (%d, %d) is not finite", x, y);
                if (position.at(x, y).w == 0.0f && ao.at(x, y) != 1.0f) return format("background pixel (%d, %d) has AO %.3f", x, y, ao.at(x, y));
                if (ao.at(x, y) < 0.0f || ao.at(x, y) > 1.0f) return format("AO at pixel (%d, %d) is %.3f, outside [0, 1]", x, y, ao.at(x, y));
            }
        return "";
    });
    g.check(2, "the Cornell box's creases are occluded", [&]() -> std::string {
        int dark = 0, covered = 0;
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x)
                if (position.at(x, y).w != 0.0f) ++covered, dark += ao.at(x, y) < 0.8f;
        return dark > covered / 100 ? "" : format("only %d of %d covered pixels have AO < 0.8: the corners and the blocks' bases should be dark", dark, covered);
    });
    g.check(1, "the lanes (" + simd::isa_name(*widest) + ", what tessera render runs) give what one pixel at a time gives", [&]() -> std::string {
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x)
                if (std::memcmp(&ao.at(x, y), &ao_lanes.at(x, y), sizeof(float)) != 0)
                    return format("pixel (%d, %d): %.6f one pixel at a time, %.6f on lanes; use select() and masks, never a branch on one lane's value, "
                                  "and no state kept between calls", x, y, ao.at(x, y), ao_lanes.at(x, y));
        return "";
    });
    g.compare(6, "Cornell box: AO equals the reference", lab::to_float_image(ao), "ao", 0.01f, 0.005f);
    return g.finish();
}
