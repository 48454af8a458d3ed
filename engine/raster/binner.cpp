#include "raster/binner.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "raster/fixed_point.hpp"

namespace tessera::raster {
namespace {

// A triangle's bounding box as one word: min_x, min_y, max_x and max_y, 16 bits each from the
// low end (SetupTriangle's order), each below 2^15 (kMaxViewport).
inline std::uint64_t box_of(const SetupTriangle& t) {
    static_assert(offsetof(SetupTriangle, min_y) == offsetof(SetupTriangle, min_x) + 2 &&
                  offsetof(SetupTriangle, max_x) == offsetof(SetupTriangle, min_x) + 4 &&
                  offsetof(SetupTriangle, max_y) == offsetof(SetupTriangle, min_x) + 6);
    static_assert(kMaxViewport + kMaxTileWidth <= (1 << 15) && kMaxViewport + kMaxTileHeight <= (1 << 15));  // and a tile's last pixel
    std::uint64_t box;
    std::memcpy(&box, &t.min_x, sizeof box);
    return box;
}

// The pixels of the tile the last reference went to, which a box is tested against in one
// word, with no division: a fine mesh's next triangle is most often in that tile again (the
// grid's 4-pixel cells: 31 in 32 in 64-pixel tiles). The box lies in it iff every 16-bit field
// of (box | top) - low and of (high | top) - box keeps its top bit: each field's difference
// is then >= 0, and none borrows from the next, as every value is below 2^15.
struct TileWindow {
    static constexpr std::uint64_t kTop = 0x8000'8000'8000'8000;
    std::uint64_t low = 0x0000'0000'7fff'7fff, high = 0;  // (as made) no box lies in it

    static TileWindow of(TileSize size, int tx, int ty) {
        const auto field = [](int v, int at) { return static_cast<std::uint64_t>(v) << at; };
        const int x = tx * size.width, y = ty * size.height;
        return {field(x, 0) | field(y, 16), field(0x7fff, 0) | field(0x7fff, 16) | field(x + size.width - 1, 32) | field(y + size.height - 1, 48)};
    }
    // (Tests for none first: random triangles, which seldom have a window, skip the word's test.)
    bool holds(const SetupTriangle& t) const {
        if (high == 0) return false;
        const std::uint64_t box = box_of(t);
        return (((box | kTop) - low) & ((high | kTop) - box) & kTop) == kTop;
    }
};

// fn(tile index) for every tile triangle t's bounding box touches, in row-major order. Returns
// the window of its tile where that is one and the tile `last` (the reference before's) again,
// else one that holds no box: made only for a second triangle in a row in one tile, it costs
// random triangles, which seldom share one, nearly nothing.
template <class Divider, class Fn>
TileWindow for_each_tile_of(const SetupTriangle& t, const TileGrid& grid, int cols, const Divider& across, const Divider& down,
                            std::size_t last, const Fn& fn) {
    const int x0 = across(t.min_x), x1 = across(t.max_x), y0 = down(t.min_y), y1 = down(t.max_y);
    // Most triangles of a fine mesh are in one tile, which the loops below would branch on
    // twice, mispredicted wherever the next triangle crosses a tile's edge (docs/performance.md, step 35).
    if (x0 == x1 && y0 == y1) [[likely]] {
        const auto tile = static_cast<std::size_t>(y0 * cols + x0);
        fn(tile);
        return tile == last ? TileWindow::of(grid.tile, x0, y0) : TileWindow{};
    }
    for (int ty = y0; ty <= y1; ++ty)
        for (int tx = x0; tx <= x1; ++tx) fn(static_cast<std::size_t>(ty * cols + tx));
    return {};
}

// fn(reference, triangle) for every triangle of range r's blocks, in order.
template <class Fn>
void for_each_triangle_of_range(const SetupList& list, std::size_t r, std::size_t ranges, const Fn& fn) {
    const std::size_t n = list.blocks();
    for (std::size_t b = r * n / ranges; b < (r + 1) * n / ranges; ++b) {
        const std::span<const SetupTriangle> tris = list.block(b).triangles;
        for (std::size_t k = 0; k < tris.size(); ++k) fn(SetupList::reference(b, k), tris[k]);
    }
}

// The ranges by the thread that set up most of each one's triangles (stable: by index within
// a thread), so that the pool's thread k, whose slice is the k-th part of them, bins about
// what it set up.
std::vector<std::size_t> ranges_by_maker(const SetupList& list, std::size_t ranges) {
    const std::size_t n = list.blocks();
    std::vector<unsigned> maker(ranges, 0);
    std::vector<std::size_t> made;
    for (std::size_t r = 0; r < ranges; ++r) {
        made.clear();
        for (std::size_t b = r * n / ranges; b < (r + 1) * n / ranges; ++b) {
            const unsigned m = list.maker(b);
            if (made.size() <= m) made.resize(m + 1, 0);
            made[m] += list.block(b).triangles.size();
        }
        if (!made.empty()) maker[r] = static_cast<unsigned>(std::max_element(made.begin(), made.end()) - made.begin());
    }
    std::vector<std::size_t> order(ranges);
    for (std::size_t r = 0; r < ranges; ++r) order[r] = r;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return maker[a] < maker[b]; });
    return order;
}

// fn(r) for every range r, on the pool's workers in `order` (or here, without one, in index order).
template <class Fn>
void for_each_range(std::size_t ranges, ThreadPool* pool, const std::vector<std::size_t>& order, const Fn& fn) {
    if (pool) pool->parallel_for(ranges, [&](std::size_t k) { fn(order[k]); });
    else for (std::size_t r = 0; r < ranges; ++r) fn(r);
}

}  // namespace

std::size_t bin_ranges(const SetupList& list, unsigned threads, std::size_t tiles) {
    constexpr std::size_t kMinRange = 4096;
    const std::size_t per_thread = std::max(1u, threads);
    std::size_t most = std::min<std::size_t>(list.blocks(), 16 * per_thread);
    // (The count keeps a slot per range and tile: at most 8 MiB of them, but 4 ranges a thread.)
    if (tiles > 0) most = std::min(most, std::max<std::size_t>(4 * per_thread, (std::size_t{1} << 20) / tiles));
    most = std::max<std::size_t>(1, most);
    return std::clamp<std::size_t>((list.size() + kMinRange - 1) / kMinRange, 1, most);
}

BinCount count_bins(const SetupList& list, const TileGrid& grid, std::size_t ranges, ThreadPool* pool) {
    BinCount c;
    c.ranges = std::max<std::size_t>(1, ranges);
    const auto tiles = static_cast<std::size_t>(grid.count());
    c.slots.assign(c.ranges * tiles, 0);
    c.order = ranges_by_maker(list, c.ranges);
    for_each_range(c.ranges, pool, c.order, [&](std::size_t r) {
        std::uint64_t* counts = c.slots.data() + r * tiles;
        // (Each a local: the loop's stores could alias the grid's and the list's fields, and
        // grid.cols() divides.)
        const int cols = grid.cols();
        // As in fill_bins: the last tile's count in a register while the references go there.
        std::size_t last = 0;
        std::uint64_t run = 0;
        TileWindow window;  // tile `last`'s, or none
        with_tile_dividers(grid, [&](const auto across, const auto down) {
            for_each_triangle_of_range(list, r, c.ranges, [&](std::uint32_t, const SetupTriangle& t) {
                if (window.holds(t)) [[likely]] {
                    ++run;
                    return;
                }
                window = for_each_tile_of(t, grid, cols, across, down, last, [&](std::size_t tile) {
                    if (tile != last) counts[last] += run, last = tile, run = 0;
                    ++run;
                });
            });
        });
        counts[last] += run;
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

Bins fill_bins(const SetupList& list, const TileGrid& grid, BinCount&& count, ThreadPool* pool) {
    const auto tiles = static_cast<std::size_t>(grid.count());
    Bins bins;
    bins.grid = grid;
    bins.references = count.references;
    bins.first.resize(tiles + 1);
    std::copy(count.slots.begin(), count.slots.begin() + static_cast<std::ptrdiff_t>(tiles), bins.first.begin());
    bins.first[tiles] = count.references;
    bins.refs.reserve(static_cast<std::size_t>(count.references));
    bins.refs.extend(static_cast<std::size_t>(count.references));
    for_each_range(count.ranges, pool, count.order, [&](std::size_t r) {
        std::uint64_t* next = count.slots.data() + r * tiles;  // this range's own row
        const int cols = grid.cols();
        std::uint32_t* const refs = bins.refs.data();
        // The tile the last reference went to, and its next slot, in registers: a triangle in the
        // same tile as the one before (most, in a fine mesh) appends without waiting on the
        // store of that tile's slot.
        std::size_t last = 0;
        std::uint32_t* at = refs + next[0];
        TileWindow window;  // as in count_bins
        with_tile_dividers(grid, [&](const auto across, const auto down) {
            for_each_triangle_of_range(list, r, count.ranges, [&](std::uint32_t ref, const SetupTriangle& t) {
                if (window.holds(t)) [[likely]] {
                    *at++ = ref;
                    return;
                }
                window = for_each_tile_of(t, grid, cols, across, down, last, [&](std::size_t tile) {
                    if (tile != last) next[last] = static_cast<std::uint64_t>(at - refs), last = tile, at = refs + next[tile];
                    *at++ = ref;
                });
            });
        });
        next[last] = static_cast<std::uint64_t>(at - refs);
    });
    return bins;
}

Bins bin_triangles(const SetupList& list, const TileGrid& grid) {
    return fill_bins(list, grid, count_bins(list, grid, 1, nullptr), nullptr);
}

}  // namespace tessera::raster
