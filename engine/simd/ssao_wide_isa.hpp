#pragma once
// The body of the vectorised SSAO, included once by each ssao_wide_<isa>.cpp with a lane count
// W. It is shaders_cpp/ssao.cpp transcribed to lanes, operation for operation, so that every
// lane rounds exactly as the scalar shader does (the order of each sum follows GLM's
// operators: mat3 * vec3 left to right, mat4 * vec4 as (c0 x + c1 y) + (c2 z + c3 w)).
// Where the scalar shader `continue`s, a lane adds exactly 0 instead.
#include "simd/interleave.hpp"
#include "simd/ssao_wide.hpp"

namespace tessera::simd {
namespace {

template <int W>
struct Vec3 {
    F<W> x, y, z;
};

template <int W>
inline Vec3<W> load3(const float* base, I<W> index) {
    return {gather<W>(base, index), gather<W>(base + 1, index), gather<W>(base + 2, index)};
}

template <int W>
inline F<W> dot(const Vec3<W>& a, const Vec3<W>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// std::copysign(1.0f, v).
template <int W>
inline F<W> sign_of(F<W> v) {
    return reinterpret_cast<F<W>>((reinterpret_cast<I<W>>(v) & splat_int<W>(static_cast<std::int32_t>(0x80000000u))) |
                                  reinterpret_cast<I<W>>(splat<W>(1.0f)));
}

// std::fmax(a, b) for b not NaN.
template <int W>
inline F<W> fmax(F<W> a, F<W> b) {
    return select<W>(a >= b, a, b);
}

// ssao.cpp's any_perpendicular (Duff et al. 2017).
template <int W>
inline Vec3<W> any_perpendicular(const Vec3<W>& n) {
    const F<W> sign = sign_of<W>(n.z);
    const F<W> a = splat<W>(-1.0f) / (sign + n.z);
    const F<W> b = n.x * n.y * a;
    return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

// ssao.cpp's ssao_tbn: columns tangent, bitangent, normal.
template <int W>
struct Tbn {
    Vec3<W> t, b, n;
};

template <int W>
inline Tbn<W> tbn_of(const Vec3<W>& normal, const Vec3<W>& noise) {
    const F<W> d = dot<W>(noise, normal);
    Vec3<W> t{noise.x - normal.x * d, noise.y - normal.y * d, noise.z - normal.z * d};
    const F<W> len = sqrt<W>(dot<W>(t, t));
    const I<W> usable = (len > 1e-4f * sqrt<W>(dot<W>(noise, noise))) & (len > 0.0f);
    const Vec3<W> fallback = any_perpendicular<W>(normal);
    t = {select<W>(usable, t.x / len, fallback.x), select<W>(usable, t.y / len, fallback.y),
         select<W>(usable, t.z / len, fallback.z)};
    // glm::cross(normal, t)
    const Vec3<W> b{normal.y * t.z - t.y * normal.z, normal.z * t.x - t.z * normal.x, normal.x * t.y - t.x * normal.y};
    return {t, b, normal};
}

// static_cast<int>(std::floor(glm::clamp(v, 0.0f, last))) for every v the scalar shader
// converts (finite), and a valid index (0) for NaN. Equal to glm::clamp except that NaN and
// -0 become +0, which truncate to the same index.
template <int W>
inline I<W> pixel_index(F<W> v, float last) {
    return to_int<W>(min<W>(select<W>(v > 0.0f, v, splat<W>(0.0f)), splat<W>(last)));
}

template <int W>
inline F<W> smoothstep01(F<W> x) {
    const F<W> t = clamp<W>(x, splat<W>(0.0f), splat<W>(1.0f));
    return t * t * (3.0f - 2.0f * t);
}

// AO for the W grid points (i0 + lane, j) with i0 + lane < i_end; `noise` is each lane's noise
// vector in this row (the 4x4 tile repeats every 4 lanes, and W is a multiple of 4).
template <int W>
inline void ssao_lanes(const SsaoWideFrame& f, int i0, int i_end, int j, const Vec3<W>& noise) {
    const int count = i_end - i0 < W ? i_end - i0 : W;
    const int y = j * f.pixel_step;
    F<W> position[4];
    Vec3<W> normal;
    if (f.pixel_step == 1) {
        // The lanes' pixels are adjacent: whole vectors, split into channels. Lanes past
        // count see zeros and are not stored.
        const std::ptrdiff_t pixel = i0 + static_cast<std::ptrdiff_t>(y) * f.width;
        F<W> n[3];
        load_planes<W, 4>(f.position + 4 * pixel, count, position);
        load_planes<W, 3>(f.normal + 3 * pixel, count, n);
        normal = {n[0], n[1], n[2]};
    } else {
        const I<W> i_raw = lane_index<W>() + i0;
        const I<W> i = select<W>(i_raw < i_end, i_raw, splat_int<W>(i_end - 1));
        const I<W> pixel = i * f.pixel_step + y * f.width;
        const I<W> p4 = pixel * 4;
        for (int c = 0; c < 4; ++c) position[c] = gather<W>(f.position + c, p4);
        normal = load3<W>(f.normal, pixel * 3);
    }
    const F<W> frag_w = position[3];
    const F<W> keep = splat<W>(1.0f - f.center_offset);
    const Vec3<W> frag_pos{position[0] * keep, position[1] * keep, position[2] * keep};
    const Tbn<W> tbn = tbn_of<W>(normal, noise);

    const float* P = f.projection;  // column c, row r at P[4c + r]
    const float width = static_cast<float>(f.width), height = static_cast<float>(f.height);
    F<W> occlusion = splat<W>(0.0f);
    for (int s = 0; s < f.kernel_size; ++s) {
        const float kx = f.kernel[3 * s], ky = f.kernel[3 * s + 1], kz = f.kernel[3 * s + 2];
        const Vec3<W> sample{frag_pos.x + (tbn.t.x * kx + tbn.b.x * ky + tbn.n.x * kz) * f.radius,
                             frag_pos.y + (tbn.t.y * kx + tbn.b.y * ky + tbn.n.y * kz) * f.radius,
                             frag_pos.z + (tbn.t.z * kx + tbn.b.z * ky + tbn.n.z * kz) * f.radius};
        const F<W> ox = (P[0] * sample.x + P[4] * sample.y) + (P[8] * sample.z + P[12]);
        const F<W> oy = (P[1] * sample.x + P[5] * sample.y) + (P[9] * sample.z + P[13]);
        const F<W> ow = (P[3] * sample.x + P[7] * sample.y) + (P[11] * sample.z + P[15]);
        const F<W> ndc_x = ox / ow, ndc_y = oy / ow;
        const I<W> valid = (ow > 0.0f) & is_finite<W>(ndc_x) & is_finite<W>(ndc_y);
        // Invalid lanes add nothing below, but still read: pixel_index keeps them in the image.
        const I<W> sx = pixel_index<W>((ndc_x * 0.5f + 0.5f) * width, width - 1.0f);
        const I<W> sy = pixel_index<W>((0.5f - ndc_y * 0.5f) * height, height - 1.0f);
        const F<W> sample_depth = gather<W>(f.view_z, sy * f.width + sx);
        const F<W> range = smoothstep01<W>(f.radius / fmax<W>(abs<W>(frag_pos.z - sample_depth), splat<W>(1e-30f)));
        const F<W> occluded = select<W>(sample_depth >= sample.z + f.bias, splat<W>(1.0f), splat<W>(0.0f));
        occlusion += select<W>(valid, occluded * range, splat<W>(0.0f));
    }
    const F<W> ao = select<W>(frag_w == 0.0f, splat<W>(1.0f), 1.0f - occlusion / static_cast<float>(f.kernel_size));
    store_first(f.out + static_cast<std::ptrdiff_t>(j) * f.out_width + i0, ao, count);
}

template <int W>
void ssao_block(const SsaoWideFrame& f, int i_begin, int i_end, int j_begin, int j_end) {
    static_assert(W % 4 == 0, "the noise tile must repeat across the lanes");
    for (int j = j_begin; j < j_end; ++j) {
        const I<W> noise_index = (((lane_index<W>() + i_begin) & 3) + (j & 3) * 4) * 3;  // the 4x4 noise tile, i, j >= 0
        const Vec3<W> noise = load3<W>(f.noise, noise_index);
        for (int i0 = i_begin; i0 < i_end; i0 += W) ssao_lanes<W>(f, i0, i_end, j, noise);
    }
}

}  // namespace
}  // namespace tessera::simd
