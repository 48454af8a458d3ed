#pragma once
// The per-tile loop: for every triangle binned to the tile, in submission order, walk the
// pixels of its bounding box inside the tile, test coverage with the integer edge functions
// and the fill-rule bias, test depth (early-z: shaders cannot change depth), and hand each
// surviving fragment to the sink with its perspective-correct varyings.
//
// Every per-pixel value is computed from that pixel's exact edge values, never accumulated
// from the tile's corner, so a pixel's result does not depend on the tile size.
#include <concepts>
#include <cstdint>
#include <span>
#include <vector>

#include "shaders_cpp/lib/invocation.hpp"
#include "core/image.hpp"
#include "raster/fixed_point.hpp"
#include "raster/setup_list.hpp"

namespace tessera::raster {

constexpr int kMaxVaryings = 16;

struct Fragment {
    int x = 0, y = 0;
    float depth = 0.0f;
    float barycentric[3] = {0, 0, 0};  // perspective-correct, in the triangle's set-up order
    const float* varyings = nullptr;   // `count` interpolated floats
    // The triangle's corner values (3 x count floats, set-up order), from which varyings[k] =
    // barycentric[0] * c[k] + barycentric[1] * c[count + k] + barycentric[2] * c[2 count + k].
    // A sink may interpolate just the varyings it reads, straight into registers.
    const float* corners = nullptr;
    const SetupTriangle* triangle = nullptr;  // for the varyings' derivatives (triangle_gradients)
    std::uint32_t draw = 0;
    std::uint32_t primitive = 0;
    bool front_facing = true;
};

// A sink whose fragment shader can discard (glTF's alpha MASK): for the draws it names, a
// fragment that passes the depth test is first handed to covers(), and only if that is true
// does it write depth and reach the sink. A GPU does the same for a shader that discards: the
// depth write waits for the shader (no early-Z).
template <class Sink>
concept CoverageTestingSink = requires(const Sink& s, const Fragment& f, std::uint32_t draw) {
    { s.tests_coverage(draw) } -> std::same_as<bool>;
    { s.covers(f) } -> std::same_as<bool>;
};

template <class Sink>
bool tests_coverage(const Sink& sink, std::uint32_t draw) {
    if constexpr (CoverageTestingSink<Sink>) return sink.tests_coverage(draw);
    else return false;
}

// Whether the sink may test coverage for any draw at all: one that says it does not lets the
// tile loop hand its whole list to the vectorised visibility kernel at once.
template <class Sink>
bool may_test_coverage(const Sink& sink) {
    if constexpr (requires { { sink.tests_any_coverage() } -> std::same_as<bool>; }) return sink.tests_any_coverage();
    else return CoverageTestingSink<Sink>;
}

template <class Sink>
bool covers(const Sink& sink, const Fragment& f) {
    if constexpr (CoverageTestingSink<Sink>) return sink.covers(f);
    else return true;
}

// GL_LESS (standard depth), GL_GREATER (reversed depth), or GL_ALWAYS (tests that count
// every fragment use it; depth is still written).
enum class DepthFunc { Less, Greater, Always };

struct TileRect {
    int x0, y0, x1, y1;  // half-open
};

// The fragment with perspective-correct weights w0..w2: varyings interpolated from the corners.
// Varying k of a fragment with perspective-correct weights w0, w1, w2 from the corners v (nv
// floats each): the one interpolation formula, used by every path that interpolates.
inline float interpolate_varying(float w0, float w1, float w2, const float* v, std::size_t nv, std::size_t k) {
    return shaders::interpolate(w0, w1, w2, v[k], v[nv + k], v[2 * nv + k]);
}

// The triangle's constants for exact varying derivatives (shaders::interpolate_derivative):
// the screen-space gradients of lambda_i / w_i. lambda_i is edge function i over the doubled
// area, and edge i grows by -(y_b - y_a) per sub-pixel step right and by (x_b - x_a) per step
// down (setup.hpp's edge_value), so per pixel by those times kSubpixelScale.
inline shaders::TriangleGradients triangle_gradients(const SetupTriangle& t) {
    shaders::TriangleGradients g;
    const double per_pixel = static_cast<double>(kSubpixelScale) / static_cast<double>(t.area);
    for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b = (i + 2) % 3;
        g.dq_dx[i] = static_cast<float>(-static_cast<double>(t.y[b] - t.y[a]) * per_pixel * t.inv_w[i]);
        g.dq_dy[i] = static_cast<float>(static_cast<double>(t.x[b] - t.x[a]) * per_pixel * t.inv_w[i]);
        g.clip_w[i] = static_cast<float>(1.0 / static_cast<double>(t.inv_w[i]));
    }
    return g;
}

inline Fragment make_fragment(const SetupTriangle& t, int x, int y, float depth, float w0, float w1, float w2, const float* v,
                              std::size_t nv, float* interpolated) {
    for (std::size_t k = 0; k < nv; ++k) interpolated[k] = interpolate_varying(w0, w1, w2, v, nv, k);
    Fragment f;
    f.x = x;
    f.y = y;
    f.depth = depth;
    f.barycentric[0] = w0;
    f.barycentric[1] = w1;
    f.barycentric[2] = w2;
    f.varyings = interpolated;
    f.corners = v;
    f.triangle = &t;
    f.draw = t.draw;
    f.primitive = t.primitive;
    f.front_facing = t.front_facing;
    return f;
}

template <class Sink>
void rasterize_tile(const TileRect& rect, std::span<const std::uint32_t> list, const SetupList& triangles, DepthFunc depth_func, ImageR32F& depth, Sink&& sink, bool depth_write = true) {
    float interpolated[kMaxVaryings], gathered[3 * kMaxVaryings];
    const auto nv = static_cast<std::size_t>(triangles.varying_count());
    for (const std::uint32_t index : list) {
        const SetupTriangle& t = triangles.triangle(index);
        const int x0 = std::max<int>(t.min_x, rect.x0), x1 = std::min<int>(t.max_x + 1, rect.x1);
        const int y0 = std::max<int>(t.min_y, rect.y0), y1 = std::min<int>(t.max_y + 1, rect.y1);
        if (x0 >= x1 || y0 >= y1) continue;
        const double inv_area = 1.0 / static_cast<double>(t.area);
        const float* v = triangles.corners(index, t, gathered);
        const bool tested = tests_coverage(sink, t.draw);
        std::int64_t step[3];
        for (int i = 0; i < 3; ++i) step[i] = -(t.y[(i + 2) % 3] - t.y[(i + 1) % 3]) * kSubpixelScale;
        for (int y = y0; y < y1; ++y) {
            const std::int64_t py = y * kSubpixelScale + kHalfPixel;
            const std::int64_t px0 = x0 * kSubpixelScale + kHalfPixel;
            std::int64_t e[3] = {edge_value(t, 0, px0, py), edge_value(t, 1, px0, py), edge_value(t, 2, px0, py)};
            for (int x = x0; x < x1; ++x, e[0] += step[0], e[1] += step[1], e[2] += step[2]) {
                if ((e[0] + t.bias[0]) < 0 || (e[1] + t.bias[1]) < 0 || (e[2] + t.bias[2]) < 0) continue;
                const double b0 = static_cast<double>(e[0]) * inv_area, b1 = static_cast<double>(e[1]) * inv_area,
                             b2 = static_cast<double>(e[2]) * inv_area;
                // Depth is affine in screen space (it was divided by w in setup).
                const auto z = static_cast<float>(b0 * t.z[0] + b1 * t.z[1] + b2 * t.z[2]);
                float& stored = depth.at(x, y);
                if (depth_func == DepthFunc::Less && !(z < stored)) continue;
                if (depth_func == DepthFunc::Greater && !(z > stored)) continue;
                // Perspective-correct weights: interpolate attribute/w and 1/w, then divide.
                const double p0 = b0 * t.inv_w[0], p1 = b1 * t.inv_w[1], p2 = b2 * t.inv_w[2];
                const double inv = 1.0 / (p0 + p1 + p2);
                const float w0 = static_cast<float>(p0 * inv), w1 = static_cast<float>(p1 * inv),
                            w2 = static_cast<float>(p2 * inv);
                const Fragment f = make_fragment(t, x, y, z, w0, w1, w2, v, nv, interpolated);
                if (tested && !covers(sink, f)) continue;
                if (depth_write) stored = z;
                sink(f);
            }
        }
    }
}

}  // namespace tessera::raster
