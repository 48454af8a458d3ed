#pragma once
// The vectorised SSAO: shaders_cpp/ssao.cpp's ssao_fragment, the same operations in the same
// order, for W pixels at a time (W = 4, 8 or 16 by the CPU). It reproduces the scalar shader
// bit for bit (tests/unit/test_ssao_wide.cpp), and the SSAO pass checks that on a sample of
// pixels of every frame, so an edited shaders_cpp/ssao.cpp is never silently bypassed.
//
// Plain arrays only: the implementation is compiled once per instruction set
// (ssao_wide_isa.hpp, instantiated by kernels_<isa>.cpp), and nothing it shares with the rest of the program may be an inline
// function compiled for a newer ISA than the CPU has.
#include "simd/isa.hpp"

namespace tessera::simd {

struct SsaoWideFrame {
    const float* position = nullptr;  // RGBA32F, view space; w = 0 for background
    const float* normal = nullptr;    // RGB32F, view space, unit
    // View-space z where covered and -infinity for background: the one value each sample
    // reads, packed 4x denser than position. -inf makes "sample_depth >= z + bias" false and
    // the range check 0, which is exactly what the scalar shader's `continue` adds: nothing.
    const float* view_z = nullptr;
    int width = 0, height = 0;        // of the G-buffer
    const float* kernel = nullptr;    // xyz per sample
    int kernel_size = 0;
    const float* noise = nullptr;     // 4x4 xyz vectors, row-major
    float projection[16] = {};        // column-major, as glm::mat4
    float radius = 0.0f, bias = 0.0f, center_offset = 0.0f;
    int pixel_step = 1;               // AO at every pixel_step-th pixel in x and y
    float* out = nullptr;             // out_width x out_height AO values
    int out_width = 0, out_height = 0;
};

// A block of the output grid: out[j][i] = ssao_fragment(i * step, j * step) for i in
// [i_begin, i_end), j in [j_begin, j_end). Small blocks keep the depth their samples read in
// cache. Needs width * height * 4 < 2^31 (32-bit gather offsets); the caller checks.
void ssao_wide_block(Isa isa, const SsaoWideFrame& f, int i_begin, int i_end, int j_begin, int j_end);

}  // namespace tessera::simd
