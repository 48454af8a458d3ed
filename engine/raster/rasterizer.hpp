#pragma once
// The rasterizer's two halves. The front end (draw, draw_all) takes shaded vertices of draw calls,
// assembles triangles, culls, clips and sets them up, in parallel over work items of up to
// 2048 triangles, each of which keeps its result as one block of the set-up list
// (setup_list.hpp), sized to what survived culling. The back end (execute) bins the
// set-up triangles into tiles and runs the tiles on the thread pool, one thread per tile.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "core/image.hpp"
#include "core/memory_ledger.hpp"
#include "core/thread_pool.hpp"
#include "raster/binner.hpp"
#include "raster/clipper.hpp"
#include "raster/setup.hpp"
#include "raster/setup_list.hpp"
#include "raster/tile_raster.hpp"
#include "raster/tile_visibility.hpp"
#include "simd/stream.hpp"

namespace tessera::raster {

struct RasterStats {
    std::uint64_t submitted = 0;    // triangles handed to draw()
    std::uint64_t culled = 0;       // back-facing, zero-area, or wholly outside the frustum
    std::uint64_t clipped = 0;      // triangles that went through the polygon clipper
    std::uint64_t nonfinite = 0;    // dropped because a vertex was NaN or infinite
    std::uint64_t binned = 0;       // set-up triangles that reached at least one tile
    std::uint64_t bin_references = 0;
};

// A draw's shaded vertices and its triangles. The rasterizer reads `clip` while it sets up
// (draw, draw_all), and `varyings` and `indices` again while it shades (execute): the triangles
// that were not clipped fetch their corners from them (setup_list.hpp), so those two must
// outlive execute.
struct DrawInput {
    std::span<const glm::vec4> clip;      // one per vertex
    std::span<const float> varyings;      // varying_count floats per vertex
    std::span<const std::uint32_t> indices;
    CullMode cull = CullMode::Back;
    std::vector<PeriodicVarying> periodic = {};
    FrontFace front = FrontFace::CounterClockwise;
};

// One draw call for draw_all: its id (Fragment::draw) and its input.
struct DrawCall {
    std::uint32_t id;
    DrawInput input;
};

class Rasterizer {
public:
    // Triangles per front-end work item: one or more draws' triangles, in submission order.
    static constexpr std::size_t kItemTriangles = 2048;
    // With a ledger, every allocation of set-up triangles and bins is reserved in it first
    // (core/memory_ledger.hpp), and refused there if it would pass the frame's budget.
    Rasterizer(Viewport viewport, TileSize tile, int varying_count, ThreadPool& pool, MemoryLedger* ledger = nullptr);

    void draw(std::uint32_t draw_id, const DrawInput& input);
    // Several draws at once, in this order: the same triangles as one draw() after another, but
    // the front-end work of all of them is spread over the threads together. `order`, where
    // given, is every index into `calls` once, in the order the threads should take their
    // vertices and triangles (the pool's first thread the first, ...): the draws in the order
    // of the tiles whose triangles they are likely to be (pipeline/passes/draw_order.hpp),
    // so that one core makes and reads most of a tile's triangles. It changes which thread
    // sets up what, never the set-up list, whose blocks stay in submission order.
    void draw_all(const std::vector<DrawCall>& calls, std::span<const std::uint32_t> order = {});

    template <class Sink>
    void execute(ImageR32F& depth, const Sink& sink);

    // As execute, but shades each covered pixel once, for its visible fragment
    // (tile_visibility.hpp), and clears as it goes: each tile sets its part of `depth` to
    // depth_clear, and calls background(x, y), on the tile's thread, for every pixel no
    // triangle covers, to write the pass's own clear values there. `depth` and the targets
    // may therefore come uninitialised. With an instruction set, the visibility phase runs
    // vectorised (the same result).
    template <class Background, class Sink>
    void execute_visible(ImageR32F& depth, float depth_clear, const Background& background, const Sink& sink,
                         std::optional<simd::Isa> isa = {});

    // With an instruction set, draw() computes the vertices' outcodes and window vertices and
    // sets the triangles up on its lanes (corner_batch.hpp, setup_batch.hpp); without, one at a
    // time, as a debugger steps through them. The same set-up triangles either way.
    void set_setup_isa(std::optional<simd::Isa> isa) { setup_isa_ = isa; }
    void set_depth_func(DepthFunc f) { depth_func_ = f; }
    // Off: fragments are depth-tested but do not write depth (glDepthMask(GL_FALSE)), as a
    // pass of blended surfaces draws over an opaque frame's depth buffer. execute() only.
    void set_depth_write(bool on) { depth_write_ = on; }
    const RasterStats& stats() const { return stats_; }
    const SetupList& triangles() const { return triangles_; }  // what draw() set up, for binning benchmarks
    int varying_count() const { return triangles_.varying_count(); }

private:
    struct Worker;
    // Every vertex's outcode and, inside the clip planes, window vertex: draw order[s]'s from
    // first_vertex[s], in runs over s.
    void compute_corners(const std::vector<DrawCall>& calls, std::span<const std::uint32_t> order,
                         const std::vector<std::size_t>& first_vertex, Outcode* codes, WindowVertex* window) const;
    // Triangles [first, end) of one draw, whose vertices' codes and window vertices these are.
    void set_up_segment(const DrawCall& call, std::uint32_t source, std::size_t first, std::size_t end, const Outcode* codes,
                        const WindowVertex* window, Worker& worker) const;

    // The clip volume: near, far, and the guard band, whose half extent is kGuardBandHalfExtent pixels.
    ClipPlanes clip_planes() const {
        return {static_cast<float>(2.0 * kGuardBandHalfExtent / viewport_.width),
                static_cast<float>(2.0 * kGuardBandHalfExtent / viewport_.height), viewport_.reversed_depth};
    }

    // Tile i of the grid, in row-major order, clipped to the viewport.
    TileRect tile_rect(std::size_t i) const {
        const int cols = grid_.cols(), tx = static_cast<int>(i) % cols, ty = static_cast<int>(i) / cols;
        const TileSize s = grid_.tile;
        return {tx * s.width, ty * s.height, std::min((tx + 1) * s.width, viewport_.width), std::min((ty + 1) * s.height, viewport_.height)};
    }

    Viewport viewport_;
    TileGrid grid_;
    ThreadPool& pool_;
    // The set-up triangles and bins, counted in the frame's memory before they are allocated.
    Bins bin(Reservation& memory) const;

    MemoryLedger* ledger_;
    SetupList triangles_;
    Reservation held_;  // triangles_
    RasterStats stats_;
    std::optional<simd::Isa> setup_isa_;
    DepthFunc depth_func_ = DepthFunc::Less;
    bool depth_write_ = true;
};

template <class Sink>
void Rasterizer::execute(ImageR32F& depth, const Sink& sink) {
    Reservation memory(ledger_);
    const Bins bins = bin(memory);
    stats_.bin_references = bins.references;
    pool_.parallel_for(static_cast<std::size_t>(grid_.count()), [&](std::size_t i) {
        const TileRect rect = tile_rect(i);
        rasterize_tile(rect, bins.tile(i), triangles_, depth_func_, depth, sink, depth_write_);
    });
}

template <class Background, class Sink>
void Rasterizer::execute_visible(ImageR32F& depth, float depth_clear, const Background& background, const Sink& sink,
                                 std::optional<simd::Isa> isa) {
    Reservation memory(ledger_);
    memory.add(tile_scratch_bytes(grid_.tile) * std::max(1u, pool_.thread_count()), "the tiles' scratch");  // each thread's (the caller is one)
    const Bins bins = bin(memory);
    stats_.bin_references = bins.references;
    pool_.parallel_for(static_cast<std::size_t>(grid_.count()), [&](std::size_t i) {
        const TileRect rect = tile_rect(i);
        for (int y = rect.y0; y < rect.y1; ++y) std::fill(&depth.at(rect.x0, y), &depth.at(rect.x0, y) + (rect.x1 - rect.x0), depth_clear);
        rasterize_tile_visible(rect, bins.tile(i), triangles_, depth_func_, depth, isa ? &*isa : nullptr,
                               background, sink);
        simd::stream_fence();  // the background may have been written by non-temporal stores
    });
}

}  // namespace tessera::raster
