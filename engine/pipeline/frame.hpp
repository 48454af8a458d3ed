#pragma once
// What one frame owns: the named buffers the passes read and write, and the report of what
// ran. A buffer is a std::optional that stays empty unless some pass needs it, so a frame
// that does not use a buffer never allocates it.
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <glm/ext/matrix_double4x4.hpp>
#include <glm/mat4x4.hpp>

#include "core/debug_break.hpp"
#include "core/image.hpp"
#include "core/memory_ledger.hpp"
#include "core/thread_pool.hpp"
#include "pipeline/frame_check.hpp"
#include "pipeline/settings.hpp"
#include "scene/scene.hpp"
#include "shaders_cpp/lib/invocation.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera {

struct FrameBuffers {
    std::optional<ImageR32F> depth;        // window depth, [0, 1]; background 1 (standard) or 0 (reversed)
    std::optional<ImageRGBA32F> position;  // view space xyz, w = 1 covered / 0 background
    std::optional<ImageRGB32F> normal;     // view space unit normal
    std::optional<ImageRGBA8> albedo;      // base colour, 8-bit sRGB (as GL_SRGB8_ALPHA8)
    std::optional<ImageRGB32F> emissive;   // only for scenes with emissive materials
    std::optional<ImageR32F> occlusion;    // baked AO, only for scenes with occlusion textures
    std::optional<ImageRG32F> material;    // metallic, roughness: only for frames lit by glTF's BRDF
    std::optional<std::vector<glm::vec3>> ssao_kernel;
    std::optional<shaders::NoiseTexture> ssao_noise;
    // Scratch of the vectorised SSAO: view-space z, -infinity for background.
    std::optional<ImageR32F> ssao_view_z;
    std::optional<ImageR32F> ssao;         // raw AO, 1 = unoccluded
    std::optional<ImageR32F> ssao_blur;
    std::optional<ImageRGB32F> lighting;   // linear HDR radiance
    std::optional<ImageRGBA8> final;       // tone-mapped, sRGB-encoded
};

struct BufferInfo {
    std::string name;
    std::string format;
    std::uint64_t bytes = 0;
};

struct PassTiming {
    std::string name;
    double ms = 0.0;
};

struct SkippedPass {
    std::string name;
    std::string reason;
};

// Work or memory a pass that did run left out, because the scene or the requested outputs do
// not need it: a varying not interpolated, a buffer not allocated.
struct LeftOut {
    std::string what;    // "varying uv0", "buffer emissive"
    std::string reason;  // "no material has a texture"
};

struct TriangleCounts {
    std::uint64_t submitted = 0, culled = 0, clipped = 0, binned = 0, nonfinite = 0;
};

struct FrameReport {
    std::vector<PassTiming> passes;
    std::vector<SkippedPass> skipped;
    std::vector<LeftOut> left_out;
    std::vector<BufferInfo> buffers;
    std::vector<std::string> varyings;
    // Per stage with more than one implementation, the one that ran ("scalar", "avx512x16").
    std::vector<std::pair<std::string, std::string>> shader_paths;
    TriangleCounts triangles;
    unsigned threads = 0;
    raster::TileSize tile{0};
    int width = 0, height = 0;
    std::string scene;
    std::string camera;
    std::string depth_mode = "standard";
    // Bytes: the peak of the frame's memory ledger, every part reserved before it was
    // allocated (buffers, shaded vertices, set-up triangles, bins); memory_parts lists them.
    std::uint64_t memory_estimate = 0;
    std::vector<std::pair<std::string, std::uint64_t>> memory_parts;

    // The path that ran for `stage` (see shader_paths), or "none" if the frame did not run it.
    std::string shader_path(const std::string& stage) const {
        for (const auto& [s, path] : shader_paths)
            if (s == stage) return path;
        return "none";
    }
};

// The camera a frame is seen through, resolved once.
struct FrameCamera {
    std::string name;
    glm::dmat4 view_d{1.0};  // world-to-camera in double: what camera-relative transforms compose with
    glm::mat4 view{1.0f};    // view_d rounded to float: the --no-camera-relative path composes in float
    glm::mat4 projection{1.0f};
    float znear = 0.1f, zfar = 100.0f;
    bool reversed_depth = false;
};

struct FrameContext {
    const Scene& scene;
    const RenderSettings& settings;
    FrameCamera camera;
    ThreadPool& pool;
    FrameBuffers buffers;
    FrameReport report;
    // What the frame allocates, counted before it does (core/memory_ledger.hpp): render_frame
    // reserves the buffers, the passes their geometry and bins.
    MemoryLedger memory;
    // The frame check, which the passes run on blocks as they go (pipeline/frame_checks.hpp).
    FrameCheck check;
};

// Where a pass should call tessera_debug_break() (--break-pixel), if anywhere.
inline BreakAt break_at(const RenderSettings& s, const char* stage) {
    if (s.break_x < 0 || (!s.break_stage.empty() && s.break_stage != stage)) return {};
    return {s.break_x, s.break_y};
}

// Runs fn(block) for bands of 8 full rows of a width x height grid (block.step 1), in
// parallel: how a screen pass hands its pixels to a shader's block entry point. Each pixel's
// value must depend only on its inputs, never on which band or thread computes it.
template <class Fn>
void for_each_band(ThreadPool& pool, int width, int height, const Fn& fn) {
    constexpr int kBand = 8;
    const int bands = (height + kBand - 1) / kBand;
    pool.parallel_for(static_cast<std::size_t>(bands), [&](std::size_t b) {
        const int y0 = static_cast<int>(b) * kBand;
        fn(shaders::Block{0, width, y0, std::min(y0 + kBand, height), 1});
    });
}

// Runs fn(x, y) for every pixel, in parallel over the same bands.
template <class Fn>
void for_each_pixel(ThreadPool& pool, int width, int height, const Fn& fn) {
    for_each_band(pool, width, height, [&](const shaders::Block& band) {
        for (int y = band.j_begin; y < band.j_end; ++y)
            for (int x = 0; x < width; ++x) fn(x, y);
    });
}

}  // namespace tessera
