#include "raster/binner.hpp"

#include <algorithm>

namespace tessera::raster {
namespace {

// fn(tile index) for every tile triangle t's bounding box touches, in row-major order.
template <class Fn>
void for_each_tile_of(const SetupTriangle& t, const TileGrid& grid, const Fn& fn) {
    const int cols = grid.cols();
    for (int ty = t.min_y / grid.tile; ty <= t.max_y / grid.tile; ++ty)
        for (int tx = t.min_x / grid.tile; tx <= t.max_x / grid.tile; ++tx) fn(static_cast<std::size_t>(ty * cols + tx));
}

// fn(r) for every range r, on the pool's workers (or here, without one).
template <class Fn>
void for_each_range(std::size_t ranges, ThreadPool* pool, const Fn& fn) {
    if (pool) pool->parallel_for(ranges, fn);
    else for (std::size_t r = 0; r < ranges; ++r) fn(r);
}

}  // namespace

std::size_t bin_ranges(std::size_t triangles, unsigned threads) {
    constexpr std::size_t kMinRange = 4096;
    return std::clamp<std::size_t>((triangles + kMinRange - 1) / kMinRange, 1, 4 * std::max(1u, threads));
}

BinCount count_bins(const std::vector<SetupTriangle>& triangles, const TileGrid& grid, std::size_t ranges, ThreadPool* pool) {
    BinCount c;
    c.ranges = std::max<std::size_t>(1, ranges);
    const auto tiles = static_cast<std::size_t>(grid.count());
    const std::size_t n = triangles.size();
    c.slots.assign(c.ranges * tiles, 0);
    for_each_range(c.ranges, pool, [&](std::size_t r) {
        std::uint64_t* counts = c.slots.data() + r * tiles;
        for (std::size_t i = r * n / c.ranges; i < (r + 1) * n / c.ranges; ++i)
            for_each_tile_of(triangles[i], grid, [&](std::size_t tile) { ++counts[tile]; });
    });
    // Tile by tile, range by range: each range's references follow the earlier ranges' in every
    // tile, which is submission order.
    std::uint64_t running = 0;
    for (std::size_t t = 0; t < tiles; ++t)
        for (std::size_t r = 0; r < c.ranges; ++r) {
            const std::uint64_t count = c.slots[r * tiles + t];
            c.slots[r * tiles + t] = running;
            running += count;
        }
    c.references = running;
    return c;
}

Bins fill_bins(const std::vector<SetupTriangle>& triangles, const TileGrid& grid, BinCount&& count, ThreadPool* pool) {
    const auto tiles = static_cast<std::size_t>(grid.count());
    const std::size_t n = triangles.size();
    Bins bins;
    bins.grid = grid;
    bins.references = count.references;
    bins.first.resize(tiles + 1);
    std::copy(count.slots.begin(), count.slots.begin() + static_cast<std::ptrdiff_t>(tiles), bins.first.begin());
    bins.first[tiles] = count.references;
    bins.refs.resize(static_cast<std::size_t>(count.references));
    for_each_range(count.ranges, pool, [&](std::size_t r) {
        std::uint64_t* next = count.slots.data() + r * tiles;  // this range's own row
        for (std::size_t i = r * n / count.ranges; i < (r + 1) * n / count.ranges; ++i)
            for_each_tile_of(triangles[i], grid, [&](std::size_t tile) { bins.refs[next[tile]++] = static_cast<std::uint32_t>(i); });
    });
    return bins;
}

Bins bin_triangles(const std::vector<SetupTriangle>& triangles, const TileGrid& grid) {
    return fill_bins(triangles, grid, count_bins(triangles, grid, 1, nullptr), nullptr);
}

}  // namespace tessera::raster
