// Lab 9 grader: glTF's metallic-roughness BRDF. Each term by the property that defines it (D
// integrates to one, V is symmetric and shadows, F runs from F0 to one, the mix by metallic),
// energy and reciprocity of the whole, then a grid of spheres against the reference's image.
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "../common/grader.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/brdf.hpp"
#include "simd/dispatch.hpp"

using namespace tessera;
using lab::format;

namespace {

using V3 = shaders::vec3<float>;
constexpr float kPi = 3.14159265358979f;

glm::vec3 g3(const V3& v) { return {v.x, v.y, v.z}; }
V3 v3(glm::vec3 v) { return {v.x, v.y, v.z}; }

shaders::BrdfTerms<float> brdf(const shaders::BrdfMaterial<float>& m, glm::vec3 n, glm::vec3 l, glm::vec3 v) {
    return shaders::brdf_metallic_roughness<float>(m, v3(n), v3(l), v3(v));
}
glm::vec3 total(const shaders::BrdfTerms<float>& t) { return g3(t.diffuse) + g3(t.specular); }

// The integral of D(h) (n.h) over the hemisphere of half vectors, by the midpoint rule in cos.
double d_integral(float alpha) {
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const float c = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
        sum += static_cast<double>(shaders::distribution_ggx<float>(c, alpha)) * c;
    }
    return sum * 2.0 * kPi / n;
}

// A white metal's directional albedo: f cos integrated over the hemisphere, the half vector
// sampled from D(h) (n.h) (Walter et al. 2007): f cos / pdf = 4 F V (n.l) (v.h) / (n.h), in
// which the student's D cancels (the first check tests it on its own).
double furnace(float roughness, float cos_v) {
    const shaders::BrdfMaterial<float> m{V3(glm::vec3(1.0f)), 1.0f, roughness};
    const glm::vec3 v(std::sqrt(1.0f - cos_v * cos_v), 0.0f, cos_v);
    const float alpha = std::max(roughness * roughness, shaders::kMinBrdfAlpha), a2 = alpha * alpha;
    const int n = 256;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const float u1 = (static_cast<float>(i) + 0.5f) / n, u2 = (static_cast<float>(j) + 0.5f) / n;
            const float cos_h = std::sqrt((1.0f - u1) / (1.0f + (a2 - 1.0f) * u1)), sin_h = std::sqrt(1.0f - cos_h * cos_h);
            const glm::vec3 h(sin_h * std::cos(2.0f * kPi * u2), sin_h * std::sin(2.0f * kPi * u2), cos_h);
            const glm::vec3 l = 2.0f * glm::dot(v, h) * h - v;
            if (l.z <= 0.0f) continue;
            const float pdf = shaders::distribution_ggx<float>(cos_h, alpha) * cos_h / (4.0f * glm::dot(v, h));
            sum += g3(brdf(m, {0, 0, 1}, l, v).specular).x * l.z / pdf;
        }
    return sum / (static_cast<double>(n) * n);
}

// Metal (top row) and dielectric (bottom row) spheres, roughness 0.15, 0.4, 0.7, 1 from left
// to right, as glTF's MetalRoughSpheres sample lays them out: seen along -z from far away (v =
// +z), lit by one directional light, each pixel's radiance f E (n.l). Only this lab's BRDF
// runs: the grader makes the normals itself, so labs 1 and 5 need not be done.
lab::FloatImage spheres_lit() {
    constexpr int kCell = 32, kW = 4 * kCell, kH = 2 * kCell;
    const float roughness[4] = {0.15f, 0.4f, 0.7f, 1.0f};
    const glm::vec3 l = glm::normalize(glm::vec3(0.5f, 0.6f, 1.0f));
    const float irradiance = 3.0f;
    lab::FloatImage img{kW, kH, 3, std::vector<float>(static_cast<std::size_t>(kW * kH * 3), 0.0f)};
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const int col = x / kCell, row = y / kCell;
            const float px = (static_cast<float>(x % kCell) + 0.5f) / kCell * 2.0f - 1.0f;
            const float py = 1.0f - (static_cast<float>(y % kCell) + 0.5f) / kCell * 2.0f;
            const float r2 = (px * px + py * py) / 0.81f;  // radius 0.9 of the cell
            if (r2 >= 1.0f) continue;
            const glm::vec3 n(px / 0.9f, py / 0.9f, std::sqrt(1.0f - r2));
            if (glm::dot(n, l) <= 0.0f) continue;
            const shaders::BrdfMaterial<float> m{row == 0 ? V3(glm::vec3(1.0f, 0.78f, 0.34f)) : V3(glm::vec3(0.7f, 0.1f, 0.1f)),
                                                 row == 0 ? 1.0f : 0.0f, roughness[col]};
            const glm::vec3 c = total(brdf(m, n, l, {0, 0, 1})) * irradiance * glm::dot(n, l);
            for (int k = 0; k < 3; ++k) img.data[img.index(x, y, k)] = c[k];
        }
    return img;
}

// The BRDF on the widest lanes (brdf_batch, W at a time) against one evaluation at a time, on
// random materials and directions; "" or what differs.
std::string check_lanes(simd::Isa isa) {
    constexpr int kCount = 257;  // not a multiple of any lane width: the last batch is partial
    Pcg32 rng(21);
    std::vector<float> in[14], out[6];
    for (auto& a : in) a.resize(kCount);
    for (auto& a : out) a.assign(kCount, -1.0f);
    for (int i = 0; i < kCount; ++i) {
        for (int k = 0; k < 3; ++k) in[k][i] = rng.next_float();
        in[3][i] = rng.next_float() < 0.3f ? 1.0f : rng.next_float();
        in[4][i] = rng.next_float() < 0.1f ? 0.0f : rng.next_float();
        in[5][i] = 0.0f, in[6][i] = 0.0f, in[7][i] = 1.0f;
        const glm::vec3 l = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float()));
        const glm::vec3 v = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float()));
        in[8][i] = l.x, in[9][i] = l.y, in[10][i] = l.z, in[11][i] = v.x, in[12][i] = v.y, in[13][i] = v.z;
    }
    shaders::BrdfBatch b;
    b.count = kCount;
    for (int c = 0; c < 3; ++c) {
        b.base_color[c] = in[c].data(), b.n[c] = in[5 + c].data(), b.l[c] = in[8 + c].data(), b.v[c] = in[11 + c].data();
        b.diffuse[c] = out[c].data(), b.specular[c] = out[3 + c].data();
    }
    b.metallic = in[3].data(), b.roughness = in[4].data();
    simd::with_lane_type(isa, [&]<class Float>() { shaders::brdf_batch<Float>(b); });
    for (int i = 0; i < kCount; ++i) {
        const shaders::BrdfTerms<float> one = brdf({V3(glm::vec3(in[0][i], in[1][i], in[2][i])), in[3][i], in[4][i]}, {0, 0, 1},
                                                   {in[8][i], in[9][i], in[10][i]}, {in[11][i], in[12][i], in[13][i]});
        const float a[6] = {one.diffuse.x, one.diffuse.y, one.diffuse.z, one.specular.x, one.specular.y, one.specular.z};
        for (int c = 0; c < 6; ++c)
            if (std::memcmp(&a[c], &out[c][static_cast<std::size_t>(i)], sizeof(float)) != 0)
                return format("evaluation %d: %.6g one at a time, %.6g on lanes (%s); use select() and masks, never a branch on one "
                              "lane's value", i, a[c], out[c][static_cast<std::size_t>(i)], c < 3 ? "diffuse" : "specular");
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab09_pbr", "Lab 9: glTF's metallic-roughness BRDF", argc, argv);

    g.check(2, "D: the GGX distribution integrates to one over the projected hemisphere", []() -> std::string {
        for (const float alpha : {0.1f, 0.3f, 0.6f, 1.0f}) {
            const double integral = d_integral(alpha);
            if (std::fabs(integral - kPi) < 0.02 * kPi)
                return lab::mistake("ggx-missing-pi", "D is missing the 1 / pi of its normalisation",
                                    format("the integral of D (n.h) at alpha %.1f is %.4f = pi: D is pi times too large", alpha, integral));
            if (std::fabs(integral - 1.0) > 0.02)
                return format("the integral of D(h) (n.h) over the hemisphere at alpha %.1f is %.4f; a distribution of "
                              "microfacet normals must integrate to 1 (Walter et al. 2007, eq. 4)", alpha, integral);
        }
        const float peak = shaders::distribution_ggx<float>(1.0f, 0.5f);
        if (std::fabs(peak - 1.0f / (kPi * 0.25f)) > 1e-4f)
            return format("D(n.h = 1) at alpha 0.5 is %.4f; at the peak D is 1 / (pi alpha^2) = %.4f", peak, 1.0f / (kPi * 0.25f));
        return "";
    });
    g.check(2, "V: the height-correlated Smith term, symmetric, 1/4 at normal incidence, falling at grazing angles", []() -> std::string {
        const float head_on = shaders::visibility_smith_ggx<float>(1.0f, 1.0f, 0.5f);
        if (std::fabs(head_on - 0.5f) < 1e-4f)
            return lab::mistake("visibility-missing-half", "V is missing its factor 1/2",
                                "V(n.l = 1, n.v = 1) = 0.5: V = G / (4 n.l n.v), and G = 1 head-on, so V is 1/4 there; the "
                                "specular lobe is twice as bright as it should be");
        if (std::fabs(head_on - 0.25f) > 1e-4f) return format("V(n.l = 1, n.v = 1) at alpha 0.5 is %.4f; G = 1 head-on, so V = 1/4", head_on);
        const float a = shaders::visibility_smith_ggx<float>(0.3f, 0.8f, 0.4f), b = shaders::visibility_smith_ggx<float>(0.8f, 0.3f, 0.4f);
        if (std::fabs(a - b) > 1e-6f) return format("V(0.3, 0.8) = %.5f but V(0.8, 0.3) = %.5f: light and view play the same part", a, b);
        // Shadowing: G falls below 1 as the light grazes, more for rougher surfaces.
        const float g_smooth = 4.0f * 0.1f * 1.0f * shaders::visibility_smith_ggx<float>(0.1f, 1.0f, 0.1f);
        const float g_rough = 4.0f * 0.1f * 1.0f * shaders::visibility_smith_ggx<float>(0.1f, 1.0f, 0.9f);
        if (!(g_rough < g_smooth && g_smooth <= 1.0f + 1e-4f && g_rough > 0.0f))
            return format("G at n.l = 0.1 (4 n.l n.v V): %.3f at alpha 0.1, %.3f at alpha 0.9; expected at most 1, and less "
                          "for the rougher surface", g_smooth, g_rough);
        return "";
    });
    g.check(2, "F: Schlick's Fresnel runs from F0 head-on to 1 at grazing", []() -> std::string {
        const V3 f0(glm::vec3(0.04f, 0.5f, 0.9f));
        if (glm::length(g3(shaders::fresnel_schlick<float>(f0, 1.0f)) - g3(f0)) > 1e-6f) return "F(v.h = 1) is not F0";
        if (glm::length(g3(shaders::fresnel_schlick<float>(f0, 0.0f)) - glm::vec3(1.0f)) > 1e-6f) return "F(v.h = 0) is not 1";
        const float half = shaders::fresnel_schlick<float>(f0, 0.5f).x;
        if (std::fabs(half - (0.04f + 0.96f / 16.0f)) < 1e-5f)
            return lab::mistake("fresnel-fourth-power", "(1 - v.h) is raised to the 4th power, not the 5th",
                                format("F(0.5) = %.5f = F0 + (1 - F0) / 16; Schlick's is F0 + (1 - F0) / 32", half));
        if (std::fabs(half - (0.04f + 0.96f / 32.0f)) > 1e-5f)
            return format("F(v.h = 0.5) with F0 = 0.04 is %.5f; expected F0 + (1 - F0) (1 - 0.5)^5 = %.5f", half, 0.04f + 0.96f / 32.0f);
        return "";
    });
    g.check(2, "the mix: metallic turns F0 from 4 % white to the base colour and the diffuse colour to black", []() -> std::string {
        const V3 red(glm::vec3(0.9f, 0.2f, 0.1f));
        const glm::vec3 f0_metal = g3(shaders::specular_f0<float>({red, 1.0f, 0.5f}));
        const glm::vec3 f0_dielectric = g3(shaders::specular_f0<float>({red, 0.0f, 0.5f}));
        if (glm::length(f0_metal - glm::vec3(0.04f)) < 1e-6f)
            return lab::mistake("f0-not-from-metallic", "F0 is 0.04 whatever the metallic",
                                "a red metal's F0 is 0.04 white: metals must reflect their base colour, so a gold sphere looks like plastic");
        if (glm::length(f0_metal - g3(red)) > 1e-6f || glm::length(f0_dielectric - glm::vec3(0.04f)) > 1e-6f)
            return "F0: expected the base colour for metallic 1 and 0.04 for metallic 0";
        const glm::vec3 c_metal = g3(shaders::diffuse_colour<float>({red, 1.0f, 0.5f}));
        if (glm::length(c_metal) > 1e-6f)
            return lab::mistake("metal-diffuses", "a metal's diffuse colour is not black",
                                format("metallic 1: diffuse colour (%.2f, %.2f, %.2f); a metal has no diffuse lobe (c_diff = base (1 - metallic))",
                                       c_metal.x, c_metal.y, c_metal.z));
        const glm::vec3 half = g3(shaders::specular_f0<float>({red, 0.5f, 0.5f}));
        if (glm::length(half - (glm::vec3(0.04f) + g3(red)) * 0.5f) > 1e-6f) return "metallic 0.5: F0 is not halfway between 0.04 and the base colour";
        if (glm::length(g3(shaders::diffuse_colour<float>({red, 0.0f, 0.5f})) - g3(red)) > 1e-6f)
            return "metallic 0: the diffuse colour is not the base colour";
        return "";
    });
    g.check(2, "f: the diffuse lobe is c_diff / pi scaled by 1 - F, the specular lobe F D V", []() -> std::string {
        const glm::vec3 n(0, 0, 1), l = glm::normalize(glm::vec3(0.4f, 0.1f, 1.0f)), v = glm::normalize(glm::vec3(-0.6f, 0.2f, 0.5f));
        const shaders::BrdfMaterial<float> m{V3(glm::vec3(0.5f, 0.4f, 0.3f)), 0.0f, 0.6f};
        const shaders::BrdfTerms<float> t = brdf(m, n, l, v);
        const glm::vec3 h = glm::normalize(v + l);
        const glm::vec3 f = g3(shaders::fresnel_schlick<float>(shaders::specular_f0<float>(m), glm::dot(v, h)));
        const glm::vec3 lambert = glm::vec3(0.5f, 0.4f, 0.3f) / kPi;
        if (glm::length(g3(t.diffuse) - lambert) < 1e-6f)
            return lab::mistake("diffuse-not-scaled-by-fresnel", "the diffuse lobe is not scaled by 1 - F",
                                "the diffuse lobe is c_diff / pi exactly: what the specular lobe reflects (F) is reflected twice");
        if (glm::length(g3(t.diffuse) - (glm::vec3(1.0f) - f) * lambert) > 1e-5f) return "the diffuse lobe is not (1 - F) c_diff / pi";
        const float alpha = 0.36f;
        const float dv = shaders::distribution_ggx<float>(glm::dot(n, h), alpha) * shaders::visibility_smith_ggx<float>(glm::dot(n, l), glm::dot(n, v), alpha);
        const float dv_unsquared = shaders::distribution_ggx<float>(glm::dot(n, h), 0.6f) *
                                   shaders::visibility_smith_ggx<float>(glm::dot(n, l), glm::dot(n, v), 0.6f);
        if (std::fabs(t.specular.x - f.x * dv_unsquared) < 1e-5f * dv_unsquared && std::fabs(dv - dv_unsquared) > 1e-3f)
            return lab::mistake("alpha-is-roughness", "alpha is the roughness itself, not its square",
                                "roughness 0.6 gives the lobe of alpha 0.6; glTF's alpha is roughness^2 = 0.36, so every surface looks rougher");
        if (std::fabs(t.specular.x - f.x * dv) > 1e-5f * std::max(1.0f, dv))
            return format("the specular lobe is %.5f; expected F D V with alpha = roughness^2 = %.5f", t.specular.x, f.x * dv);
        return "";
    });
    g.check(2, "white furnace: a white metal reflects at most what it receives, and nearly all when smooth", []() -> std::string {
        for (const float roughness : {0.1f, 0.3f, 0.7f, 1.0f})
            for (const float cos_v : {1.0f, 0.5f}) {
                const double a = furnace(roughness, cos_v);
                if (a > 1.01)
                    return format("roughness %.1f, n.v = %.1f: a white metal reflects %.3f of a white sky; more than 1 creates "
                                  "energy (check V's 1/2 and F)", roughness, cos_v, a);
                if (roughness <= 0.3f && a < 0.9)
                    return format("roughness %.1f, n.v = %.1f: a smooth white metal reflects only %.3f; expected above 0.9", roughness, cos_v, a);
            }
        return "";
    });
    g.check(1, "reciprocity: f(l, v) = f(v, l)", []() -> std::string {
        Pcg32 rng(9);
        for (int i = 0; i < 100; ++i) {
            const glm::vec3 l = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() + 0.1f));
            const glm::vec3 v = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() + 0.1f));
            const shaders::BrdfMaterial<float> m{V3(glm::vec3(rng.next_float(), rng.next_float(), rng.next_float())), rng.next_float(),
                                                 rng.next_float()};
            const glm::vec3 a = total(brdf(m, {0, 0, 1}, l, v)), b = total(brdf(m, {0, 0, 1}, v, l));
            if (glm::length(a - b) > 1e-4f * std::max(1.0f, glm::length(a))) return "swapping the light and view directions changes f";
        }
        return "";
    });
    g.check(1, "finite at roughness 0 and at grazing angles", []() -> std::string {
        for (const float roughness : {0.0f, 1e-6f})
            for (const glm::vec3 l : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 0, 1e-7f)), glm::vec3(1, 0, 0)}) {
                const glm::vec3 f = total(brdf({V3(glm::vec3(1.0f)), 0.5f, roughness}, {0, 0, 1}, l, l));
                for (int c = 0; c < 3; ++c)
                    if (!std::isfinite(f[c]) || f[c] < 0.0f)
                        return format("roughness %g, light and eye at %.2g above the horizon: f = %g; clamp alpha by kMinBrdfAlpha and "
                                      "the cosines by kMinBrdfCosine", roughness, l.z, f[c]);
            }
        return "";
    });

    // What `tessera render` runs: the same file on the CPU's widest lanes, W pixels at once.
    const std::optional<simd::Isa> widest = simd::available_isas().front();
    g.check(1, "the lanes (" + simd::isa_name(*widest) + ", what tessera render runs) give what one pixel at a time gives",
            [&]() -> std::string { return check_lanes(*widest); });

    // The spheres lit by this BRDF, against the reference's.
    g.compare(3, "metal and dielectric spheres, smooth to rough, lit by one light", spheres_lit(), "spheres_lit", 1e-4f, 0.0f);
    return g.finish();
}
