#pragma once
// Binning: every set-up triangle is appended to the list of each screen tile its bounding box
// touches. Lists keep submission order, which with a per-pixel depth test (and nothing
// order-dependent besides) is what makes the image independent of the thread count.
//
// Counted first, then filled, each in parallel over ranges of the list's blocks: the count gives every
// range its own slots in every tile's list, in range order, so the lists are one array of
// exactly their total size whose contents do not depend on how many ranges or threads made
// them; and its bytes are known, and checked against the frame's memory budget, before it
// is allocated.
#include <cstdint>
#include <span>
#include <vector>

#include "core/thread_pool.hpp"
#include "core/trivial_array.hpp"
#include "raster/setup_list.hpp"
#include "raster/tile_size.hpp"

namespace tessera::raster {

struct TileGrid {
    int width = 0, height = 0;  // viewport, pixels
    TileSize tile;
    int cols() const { return (width + tile.width - 1) / tile.width; }
    int rows() const { return (height + tile.height - 1) / tile.height; }
    int count() const { return cols() * rows(); }
};

// floor(p / tile) for a pixel coordinate p in [0, kMaxViewport) by one multiplication instead
// of a division (binning divides four bounds per triangle, twice): with m = floor(2^32 / tile) + 1,
// m tile = 2^32 + e with 0 < e <= tile, so p m / 2^32 exceeds p / tile by less than p / 2^32,
// which leaves the floor unchanged while p tile < 2^32 (here below 2^26: p < 2^14, a tile edge at most 2^12).
struct TileDivider {
    explicit TileDivider(int tile) : m((std::uint64_t{1} << 32) / static_cast<std::uint64_t>(tile) + 1) {}
    int operator()(int p) const { return static_cast<int>((static_cast<std::uint64_t>(p) * m) >> 32); }
    std::uint64_t m;
};

// floor(p / tile) by a shift, for a tile edge that is a power of two, as the default 2048x16 is:
// TileDivider's four multiplications per triangle and pass wait on the core's one 64-bit
// multiplier, four shifts on none (docs/performance.md, step 36).
struct TileShift {
    explicit TileShift(int tile) : k(__builtin_ctz(static_cast<unsigned>(tile))) {}
    int operator()(int p) const { return p >> k; }
    int k;
};

// fn(across, down) with the grid's dividers of columns and rows: shifts where both tile edges
// are powers of two, else multiplications.
template <class Fn>
void with_tile_dividers(const TileGrid& grid, const Fn& fn) {
    const auto power_of_two = [](int edge) { return (edge & (edge - 1)) == 0; };
    if (power_of_two(grid.tile.width) && power_of_two(grid.tile.height)) fn(TileShift(grid.tile.width), TileShift(grid.tile.height));
    else fn(TileDivider(grid.tile.width), TileDivider(grid.tile.height));
}

struct Bins {
    TileGrid grid;
    std::vector<std::uint64_t> first;  // tile i's references are refs[first[i], first[i + 1]), row-major
    TrivialArray<std::uint32_t> refs;  // triangles, as SetupList references (not zeroed first: the fill writes each)
    std::uint64_t references = 0;      // refs.size(): the binning cost

    std::span<const std::uint32_t> tile(std::size_t i) const {
        return {refs.data() + first[i], static_cast<std::size_t>(first[i + 1] - first[i])};
    }
};

// The first pass, and what the second needs: where each range's references go in each tile.
struct BinCount {
    std::size_t ranges = 1;
    std::vector<std::uint64_t> slots;  // [range * tiles + tile]: that range's first slot in the tile's list
    std::vector<std::size_t> order;    // the ranges in the order the pool's threads take them
    std::uint64_t references = 0;
    // What the lists will allocate (the count itself is already allocated).
    std::uint64_t bin_bytes(const TileGrid& grid) const {
        return references * sizeof(std::uint32_t) + (static_cast<std::uint64_t>(grid.count()) + 1) * sizeof(std::uint64_t);
    }
};

// The ranges for a list on a pool of `threads` workers: up to 16 per worker, of at least 4096
// triangles each, and never more than the list has blocks (a range is whole blocks). The
// pool's threads take the ranges in the order of the thread that set up most of each one's
// triangles (SetupList::maker), so that each reads what its own core's cache holds; that
// needs ranges fine enough to have one maker each (docs/performance.md, step 50).
// `tiles`, where given, bounds them by the count's slots (one per range and tile).
std::size_t bin_ranges(const SetupList& list, unsigned threads, std::size_t tiles = 0);
BinCount count_bins(const SetupList& list, const TileGrid& grid, std::size_t ranges, ThreadPool* pool);
// The second pass: the lists (consumes the count's slots).
Bins fill_bins(const SetupList& list, const TileGrid& grid, BinCount&& count, ThreadPool* pool);
// Both, on the calling thread.
Bins bin_triangles(const SetupList& list, const TileGrid& grid);

}  // namespace tessera::raster
