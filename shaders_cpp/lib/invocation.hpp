#pragma once
// How the engine runs a shader: over a block of pixels, one invocation at a time, where an
// invocation is one pixel (Float = float) or W adjacent pixels of a row in lockstep
// (Float = simd::F<W>), as a GPU runs a warp. The types here cross from the engine into the
// shader objects of every instruction set, so they live outside the ISA namespaces.
#include "simd/lanes.hpp"

namespace tessera::shaders {

// A rectangle of the grid a pass computes: cells [i_begin, i_end) x [j_begin, j_end), cell
// (i, j) at pixel (i, j) * step (step 2: a half-resolution pass).
struct Block {
    int i_begin = 0, i_end = 0, j_begin = 0, j_end = 0;
    int step = 1;
};

// The pixels one invocation shades: cells (i0 + lane, j) for each lane below `count`.
template <class Float>
struct Invocation {
    int i0 = 0, j = 0;
    int step = 1;
    int count = simd::kWidth<Float>;  // lanes inside the block; the others compute, never store

    simd::IntOf<Float> cell_x() const { return simd::lane_indices<Float>() + i0; }
    simd::IntOf<Float> cell_y() const { return simd::IntOf<Float>{} + j; }
    simd::IntOf<Float> pixel_x() const { return cell_x() * step; }
    simd::IntOf<Float> pixel_y() const { return cell_y() * step; }
};

inline namespace TESSERA_ISA_NAMESPACE {

// The rasterizer's attribute interpolation: the corners' values c0, c1, c2 weighted by the
// fragment's perspective-correct barycentrics, summed in this order. The one formula for every
// path (raster::make_fragment, the G-buffer's runs), so a varying has the same bits in each.
template <class Float>
inline Float interpolate(Float w0, Float w1, Float w2, float c0, float c1, float c2) {
    return w0 * c0 + w1 * c1 + w2 * c2;
}

// A triangle's screen-space gradients for exact varying derivatives: with lambda_i the linear
// (screen-space) barycentrics and w_i the corners' clip w, q_i = lambda_i / w_i is linear in
// screen space, so dq_i/dx and dq_i/dy are constants of the triangle (pixels right, rows down).
struct TriangleGradients {
    float dq_dx[3] = {0, 0, 0}, dq_dy[3] = {0, 0, 0};
    float clip_w[3] = {1, 1, 1};
};

// dv/dx (or dv/dy, given dq_dy) of a perspective-correct varying v = sum q_i c_i / Q, Q = sum
// q_i, at a fragment with perspective-correct weights b_i = q_i / Q:
//     dv/dx = sum_i dq_i/dx (c_i - v) / Q,   with 1/Q = sum_i b_i w_i.
// This is GLSL's dFdx(v), exact at the pixel, where a GPU takes differences across a 2x2 quad
// (docs/pipeline.md, "Texture filtering", says why Tessera does not).
template <class Float>
inline Float interpolate_derivative(Float w0, Float w1, Float w2, const float (&dq)[3], const float (&clip_w)[3], float c0,
                                    float c1, float c2, Float v) {
    const Float inv_q = w0 * clip_w[0] + w1 * clip_w[1] + w2 * clip_w[2];
    return inv_q * (((Float{} + c0) - v) * dq[0] + ((Float{} + c1) - v) * dq[1] + ((Float{} + c2) - v) * dq[2]);
}

// Every invocation of a block, row by row, left to right. Full invocations go two per step, so
// that the core sees two independent chains of dependent operations at once: the composite and
// the blur are bound by such a chain's latency (docs/performance.md, step 21).
template <class Float, class Fn>
inline void for_each_invocation(const Block& b, Fn&& fn) {
    constexpr int W = simd::kWidth<Float>;
    for (int j = b.j_begin; j < b.j_end; ++j) {
        // (A full invocation's count is the constant W, which lets the shader drop its
        // part-vector paths there.)
        const auto at = [&](int i0, int count) {
            Invocation<Float> inv;
            inv.i0 = i0, inv.j = j, inv.step = b.step, inv.count = count;
            return inv;
        };
        int i0 = b.i_begin;
        for (; i0 + 2 * W <= b.i_end; i0 += 2 * W) fn(at(i0, W)), fn(at(i0 + W, W));
        for (; i0 < b.i_end; i0 += W) fn(at(i0, b.i_end - i0 < W ? b.i_end - i0 : W));
    }
}

}  // namespace TESSERA_ISA_NAMESPACE
}  // namespace tessera::shaders

// The lane types a shader object is compiled for (shaders_cpp/CMakeLists.txt sets
// TESSERA_ISA): the base object has the scalar instantiation and 4 lanes (SSE2, or the
// portable vector code elsewhere), the avx2 object 8 lanes, the avx512 object 16.
#define TESSERA_LANES_base(M, ...) M(float, __VA_ARGS__) M(::tessera::simd::F<4>, __VA_ARGS__)
#define TESSERA_LANES_avx2(M, ...) M(::tessera::simd::F<8>, __VA_ARGS__)
#define TESSERA_LANES_avx512(M, ...) M(::tessera::simd::F<16>, __VA_ARGS__)
#define TESSERA_LANES_OF(isa) TESSERA_ISA_CAT(TESSERA_LANES_, isa)
#define TESSERA_ENTRY_ONE(T, name, ...) template void name<T>(__VA_ARGS__);
// Instantiates the shader entry point `name` (a function template over Float, with these
// parameter types) for every lane type of this object: the engine calls the one this CPU runs.
#define TESSERA_SHADER_ENTRY(name, ...) TESSERA_LANES_OF(TESSERA_ISA)(TESSERA_ENTRY_ONE, name, __VA_ARGS__)
// What only the base object defines: the scalar helpers that tests and graders call directly.
#if TESSERA_ISA_IS_BASE
#define TESSERA_SCALAR_ONLY(...) __VA_ARGS__
#else
#define TESSERA_SCALAR_ONLY(...)
#endif
