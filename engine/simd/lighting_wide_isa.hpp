#pragma once
// The body of the vectorised lighting, included by each kernels_<isa>.cpp with a lane count W.
// Each line follows lighting.cpp; the order of every sum and product is GLM's and the
// standard library's (glm::normalize(v) = v * (1 / sqrt(dot(v, v))), std::max(a, b) =
// a < b ? b : a, std::clamp(v, lo, hi) = v < lo ? lo : hi < v ? hi : v). Where the shader
// skips a light (n.l <= 0) a lane adds exactly +0, which the final clamp cannot tell apart.
#include "simd/interleave.hpp"
#include "simd/lighting_wide.hpp"

namespace tessera::simd {
namespace {

template <int W>
struct Rgb {
    F<W> r, g, b;
};

template <int W> inline F<W> std_max(F<W> a, F<W> b) { return select<W>(a < b, b, a); }
template <int W> inline F<W> std_min(F<W> a, F<W> b) { return select<W>(b < a, b, a); }
template <int W>
inline F<W> std_clamp(F<W> v, float lo, float hi) {
    return select<W>(v < lo, splat<W>(lo), select<W>(hi < v, splat<W>(hi), v));
}

template <int W>
inline Rgb<W> normalize(const Rgb<W>& v) {
    const F<W> inv = 1.0f / sqrt<W>(v.r * v.r + v.g * v.g + v.b * v.b);
    return {v.r * inv, v.g * inv, v.b * inv};
}

template <int W>
inline F<W> dot(const Rgb<W>& a, const Rgb<W>& b) {
    return a.r * b.r + a.g * b.g + a.b * b.b;
}

// lighting.cpp's range_window, for a light with range > 0.
template <int W>
inline F<W> range_window(F<W> d, float range) {
    const F<W> r = d / range;
    const F<W> w = std_clamp<W>(1.0f - r * r * r * r, 0.0f, 1.0f);
    return w * w;
}

// Pixels p .. p + count - 1 (count <= W) of the frame, counted row by row: whole vectors of
// each buffer are loaded as they lie and split into channel planes (simd/interleave.hpp).
// Lanes past count see zeros (background) and are not stored.
template <int W>
inline void lighting_lanes(const LightingWideFrame& f, std::ptrdiff_t p, int count) {
    constexpr float kPi = 3.14159265358979f, kMinLightDistance = 1e-3f, kMaxRadiance = 1e30f;
    F<W> position[4], normal[3];
    load_planes<W, 4>(f.position + 4 * p, count, position);
    load_planes<W, 3>(f.normal + 3 * p, count, normal);
    const Rgb<W> pos{position[0], position[1], position[2]};
    const I<W> covered = position[3] != 0.0f;
    const Rgb<W> n{normal[0], normal[1], normal[2]};
    I<W> rgba{};
    if (count == W) __builtin_memcpy(&rgba, f.albedo + 4 * p, sizeof rgba);
    else __builtin_memcpy(&rgba, f.albedo + 4 * p, 4 * static_cast<std::size_t>(count));
    const Rgb<W> albedo{gather<W>(f.srgb_to_linear, rgba & 0xff), gather<W>(f.srgb_to_linear, (rgba >> 8) & 0xff),
                        gather<W>(f.srgb_to_linear, (rgba >> 16) & 0xff)};
    const F<W> ao = f.ao ? load_first<F<W>>(f.ao + p, count) : splat<W>(1.0f);

    const Rgb<W> v = normalize<W>({-pos.r, -pos.g, -pos.b});
    Rgb<W> colour{f.ambient[0] * albedo.r * ao, f.ambient[1] * albedo.g * ao, f.ambient[2] * albedo.b * ao};
    const float specular_scale = f.specular * (f.shininess + 8.0f) / (8.0f * kPi);
    for (int k = 0; k < f.light_count; ++k) {
        const LightWide& light = f.lights[k];
        Rgb<W> l, irradiance;
        if (light.type == 2) {
            l = {splat<W>(-light.direction[0]), splat<W>(-light.direction[1]), splat<W>(-light.direction[2])};
            irradiance = {splat<W>(light.intensity[0]), splat<W>(light.intensity[1]), splat<W>(light.intensity[2])};
        } else {
            const Rgb<W> to_light{light.position[0] - pos.r, light.position[1] - pos.g, light.position[2] - pos.b};
            const F<W> d = std_max<W>(sqrt<W>(dot<W>(to_light, to_light)), splat<W>(kMinLightDistance));
            l = {to_light.r / d, to_light.g / d, to_light.b / d};
            F<W> falloff = (light.range <= 0.0f ? splat<W>(1.0f) : range_window<W>(d, light.range)) / (d * d);
            if (light.type == 1) {
                const F<W> cd = light.direction[0] * -l.r + light.direction[1] * -l.g + light.direction[2] * -l.b;
                const float width = light.cos_inner - light.cos_outer < 1e-4f ? 1e-4f : light.cos_inner - light.cos_outer;
                const F<W> t = std_clamp<W>((cd - light.cos_outer) / width, 0.0f, 1.0f);
                falloff *= t * t;
            }
            irradiance = {light.intensity[0] * falloff, light.intensity[1] * falloff, light.intensity[2] * falloff};
        }
        const F<W> n_dot_l = dot<W>(n, l);
        const I<W> lit = (n_dot_l > 0.0f) & covered;
        const Rgb<W> h = normalize<W>({l.r + v.r, l.g + v.g, l.b + v.b});
        const F<W> n_dot_h = std_max<W>(dot<W>(n, h), splat<W>(0.0f));
        F<W> power{};
        for (int lane = 0; lane < W; ++lane)
            if (lit[lane]) power[lane] = __builtin_powf(n_dot_h[lane], f.shininess);
        const F<W> specular = specular_scale * power;
        const Rgb<W> diffuse{albedo.r / kPi, albedo.g / kPi, albedo.b / kPi};
        colour.r += select<W>(lit, (diffuse.r + specular) * irradiance.r * n_dot_l, splat<W>(0.0f));
        colour.g += select<W>(lit, (diffuse.g + specular) * irradiance.g * n_dot_l, splat<W>(0.0f));
        colour.b += select<W>(lit, (diffuse.b + specular) * irradiance.b * n_dot_l, splat<W>(0.0f));
    }
    if (f.emissive) {
        F<W> emissive[3];
        load_planes<W, 3>(f.emissive + 3 * p, count, emissive);
        colour.r += emissive[0];
        colour.g += emissive[1];
        colour.b += emissive[2];
    }
    const F<W> zero = splat<W>(0.0f), cap = splat<W>(kMaxRadiance);
    const I<W> show = covered;  // background stays black
    const F<W> out[3] = {select<W>(show & (colour.r > 0.0f), std_min<W>(colour.r, cap), zero),
                         select<W>(show & (colour.g > 0.0f), std_min<W>(colour.g, cap), zero),
                         select<W>(show & (colour.b > 0.0f), std_min<W>(colour.b, cap), zero)};
    store_planes<W, 3>(f.out + 3 * p, out, count);
}

// A band of rows is one contiguous run of pixels.
template <int W>
void lighting_rows(const LightingWideFrame& f, int row_begin, int row_end) {
    const std::ptrdiff_t end = static_cast<std::ptrdiff_t>(row_end) * f.width;
    for (std::ptrdiff_t p = static_cast<std::ptrdiff_t>(row_begin) * f.width; p < end; p += W)
        lighting_lanes<W>(f, p, end - p < W ? static_cast<int>(end - p) : W);
}

}  // namespace
}  // namespace tessera::simd
