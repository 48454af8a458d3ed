#pragma once
// How a shader reads its input buffers and writes its output: the invocation's own pixels
// (GLSL's texelFetch at gl_FragCoord) and texels anywhere else (a gather), for one pixel or
// for W pixels of a row at once. The loads and stores themselves are the engine's machinery
// (engine/simd/): whole vectors split into channels where the lanes' pixels are adjacent.
#include <algorithm>
#include <array>

#include "core/color.hpp"
#include "core/image.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/texture.hpp"
#include "shaders_cpp/lib/vec.hpp"
#include "simd/interleave.hpp"

namespace tessera::shaders {
inline namespace TESSERA_ISA_NAMESPACE {

namespace texture_detail {
// The C channels (of an image of C floats per texel) of the texel at offset (dx, dy) from each
// lane's own pixel, the coordinates clamped to the image (GL_CLAMP_TO_EDGE; lanes past the
// invocation's count read an edge texel, never stored). A row's lanes share y, so only x can
// need clamping, and only near the left and right edges: elsewhere, at full resolution, the
// lanes' texels are adjacent and load as whole vectors.
template <int C, class Float, class Texel>
inline void load_channels(const Image<Texel>& image, const Invocation<Float>& inv, int dx, int dy, Float (&out)[C]) {
    const float* texels = reinterpret_cast<const float*>(image.data());
    const int w = image.width(), h = image.height();
    const int y = std::clamp(inv.j * inv.step + dy, 0, h - 1);
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y) * w;
    const int x0 = inv.i0 * inv.step + dx;
    if constexpr (kScalar<Float>) {
        const float* t = texels + C * (row + std::clamp(x0, 0, w - 1));
        for (int c = 0; c < C; ++c) out[c] = t[c];
    } else {
        if (inv.step == 1 && x0 >= 0 && x0 + inv.count <= w) {
            if constexpr (C == 1) out[0] = simd::load_first<Float>(texels + row + x0, inv.count);
            else simd::load_planes<kWidth<Float>, C>(texels + C * (row + x0), inv.count, out);
            return;
        }
        IntOf<Float> x = inv.pixel_x() + dx;
        x = simd::select(x < 0, IntOf<Float>{} + 0, x);
        x = simd::select(x > w - 1, IntOf<Float>{} + (w - 1), x);
        const IntOf<Float> index = (x + static_cast<int>(row)) * C;
        for (int c = 0; c < C; ++c) out[c] = simd::gather<Float>(texels + c, index);
    }
}

}  // namespace texture_detail

// The invocation's own texel of a buffer (texelFetch(buffer, ivec2(gl_FragCoord.xy), 0)).
template <class Float>
inline Float texel(const ImageR32F& image, const Invocation<Float>& inv) {
    Float c[1];
    texture_detail::load_channels<1>(image, inv, 0, 0, c);
    return c[0];
}
template <class Float>
inline vec2<Float> texel(const ImageRG32F& image, const Invocation<Float>& inv) {
    Float c[2];
    texture_detail::load_channels<2>(image, inv, 0, 0, c);
    return {c[0], c[1]};
}
template <class Float>
inline vec3<Float> texel(const ImageRGB32F& image, const Invocation<Float>& inv) {
    Float c[3];
    texture_detail::load_channels<3>(image, inv, 0, 0, c);
    return {c[0], c[1], c[2]};
}
template <class Float>
inline vec4<Float> texel(const ImageRGBA32F& image, const Invocation<Float>& inv) {
    Float c[4];
    texture_detail::load_channels<4>(image, inv, 0, 0, c);
    return {c[0], c[1], c[2], c[3]};
}

// The texel at offset (dx, dy) from each lane's own pixel, clamped to the image
// (texelFetch with GL_CLAMP_TO_EDGE: the border texels repeat).
template <class Float>
inline Float texel_clamped(const ImageR32F& image, const Invocation<Float>& inv, int dx, int dy) {
    Float c[1];
    texture_detail::load_channels<1>(image, inv, dx, dy, c);
    return c[0];
}
template <class Float>
inline vec4<Float> texel_clamped(const ImageRGBA32F& image, const Invocation<Float>& inv, int dx, int dy) {
    Float c[4];
    texture_detail::load_channels<4>(image, inv, dx, dy, c);
    return {c[0], c[1], c[2], c[3]};
}

// The invocation's own texel of an 8-bit sRGB buffer (GL_SRGB8_ALPHA8), decoded to linear RGB
// by the 256-entry table the sampler uses (core/color.hpp).
template <class Float>
inline vec3<Float> texel_srgb8(const ImageRGBA8& image, const Invocation<Float>& inv) {
    const float* table = srgb8_to_linear_table();
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(inv.j) * inv.step * image.width();
    if constexpr (kScalar<Float>) {
        const glm::u8vec4 a = image.data()[row + static_cast<std::ptrdiff_t>(inv.i0) * inv.step];
        return {table[a.r], table[a.g], table[a.b]};
    } else {
        IntOf<Float> word;
        if (inv.step == 1) {
            word = simd::load_first<IntOf<Float>>(reinterpret_cast<const std::int32_t*>(image.data() + row + inv.i0), inv.count);
        } else {
            const IntOf<Float> cell = simd::select(inv.cell_x() < inv.i0 + inv.count, inv.cell_x(), IntOf<Float>{} + (inv.i0 + inv.count - 1));
            word = simd::gather_words<kWidth<Float>>(image.data(), cell * inv.step + static_cast<int>(row));
        }
        return {simd::gather<Float>(table, word & 0xff), simd::gather<Float>(table, (word >> 8) & 0xff),
                simd::gather<Float>(table, (word >> 16) & 0xff)};
    }
}

// Texel `index` of each lane from a small texture held as an array of N vec3 (the SSAO noise:
// 16 texels), which must be valid. (simd::gather_table: register permutes where it fits.)
template <class Float, std::size_t N>
inline vec3<Float> texel_at(const std::array<glm::vec3, N>& texture, IntOf<Float> index) {
    constexpr int kFloats = static_cast<int>(3 * N);
    const float* t = &texture.front().x;
    const IntOf<Float> x = index * 3;
    return {simd::gather_table<kFloats, Float>(t, x), simd::gather_table<kFloats, Float>(t, x + 1),
            simd::gather_table<kFloats, Float>(t, x + 2)};
}

// The texel at (x, y) of each lane, which must lie inside the image (texelFetch anywhere).
template <class Float>
inline Float texel_at(const ImageR32F& image, IntOf<Float> x, IntOf<Float> y) {
    return simd::gather<Float>(image.data(), y * image.width() + x);
}

// Writes each lane's value to its own cell of `out` (an image of the invocation grid's size).
template <class Float>
inline void store(ImageR32F& out, const Invocation<Float>& inv, Float value) {
    float* p = out.data() + static_cast<std::ptrdiff_t>(inv.j) * out.width() + inv.i0;
    if constexpr (kScalar<Float>) *p = value;
    else simd::store_first(p, value, inv.count);
}
template <class Float>
inline void store(ImageRG32F& out, const Invocation<Float>& inv, const vec2<Float>& value) {
    float* p = &out.data()[static_cast<std::ptrdiff_t>(inv.j) * out.width() + inv.i0].x;
    if constexpr (kScalar<Float>) {
        p[0] = value.x, p[1] = value.y;
    } else {
        const Float planes[2] = {value.x, value.y};
        simd::store_planes<kWidth<Float>, 2>(p, planes, inv.count);
    }
}
template <class Float>
inline void store(ImageRGB32F& out, const Invocation<Float>& inv, const vec3<Float>& value) {
    float* p = &out.data()[static_cast<std::ptrdiff_t>(inv.j) * out.width() + inv.i0].x;
    if constexpr (kScalar<Float>) {
        p[0] = value.x, p[1] = value.y, p[2] = value.z;
    } else {
        const Float planes[3] = {value.x, value.y, value.z};
        simd::store_planes<kWidth<Float>, 3>(p, planes, inv.count);
    }
}

template <class Float>
inline void store(ImageRGBA32F& out, const Invocation<Float>& inv, const vec4<Float>& value) {
    float* p = &out.data()[static_cast<std::ptrdiff_t>(inv.j) * out.width() + inv.i0].x;
    if constexpr (kScalar<Float>) {
        p[0] = value.x, p[1] = value.y, p[2] = value.z, p[3] = value.w;
    } else {
        const Float planes[4] = {value.x, value.y, value.z, value.w};
        simd::store_planes<kWidth<Float>, 4>(p, planes, inv.count);
    }
}

namespace texture_detail {
// The lanes' lookups, one lane at a time, out of line, with the binding and the coordinates
// passed by value. Indexing a vector by lane, and the calls, need the coordinates in memory:
// inlined into the shader, they kept the shader's whole input there on every path, textured
// or not; and a binding by reference would keep the shader's uniforms in memory, where the
// G-buffer's copy for untextured draws must see its bindings empty (docs/performance.md,
// steps 23 and 24).
template <class Float>
[[gnu::noinline]] vec4<Float> sample_lanes(const TextureBinding tex, vec2<Float> uv, vec2<Float> duv_dx, vec2<Float> duv_dy) {
    vec4<Float> r{};
    for (int l = 0; l < kWidth<Float>; ++l) {
        const glm::vec4 t = texture_grad(tex, glm::vec2(uv.x[l], uv.y[l]), glm::vec2(duv_dx.x[l], duv_dx.y[l]),
                                         glm::vec2(duv_dy.x[l], duv_dy.y[l]));
        r.x[l] = t.r, r.y[l] = t.g, r.z[l] = t.b, r.w[l] = t.a;
    }
    return r;
}
}  // namespace texture_detail

// GLSL's textureGrad(sampler, uv, dFdx(uv), dFdy(uv)) for each lane: the texture unit
// (shaders_cpp/texture.cpp: wrap modes, level of detail, filtering), run for one lane's
// coordinates at a time, as a GPU's texture unit serves each lane of a warp.
template <class Float>
inline vec4<Float> sample(const TextureBinding& tex, const vec2<Float>& uv, const vec2<Float>& duv_dx, const vec2<Float>& duv_dy) {
    if constexpr (kScalar<Float>) {
        const glm::vec4 t = texture_grad(tex, glm::vec2(uv.x, uv.y), glm::vec2(duv_dx.x, duv_dx.y), glm::vec2(duv_dy.x, duv_dy.y));
        return {t.r, t.g, t.b, t.a};
    } else {
        return texture_detail::sample_lanes(tex, uv, duv_dx, duv_dy);
    }
}

// Writes each lane's 8-bit codes (each in 0..255) to its own cell of an RGBA8 image.
template <class Float>
inline void store(ImageRGBA8& out, const Invocation<Float>& inv, const vec4<IntOf<Float>>& rgba) {
    glm::u8vec4* p = out.data() + static_cast<std::ptrdiff_t>(inv.j) * out.width() + inv.i0;
    if constexpr (kScalar<Float>) {
        *p = glm::u8vec4(rgba.x, rgba.y, rgba.z, rgba.w);
    } else {
        const IntOf<Float> word = rgba.x | (rgba.y << 8) | (rgba.z << 16) | (rgba.w << 24);
        simd::store_first(reinterpret_cast<std::int32_t*>(p), word, inv.count);
    }
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::shaders
