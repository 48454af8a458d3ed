#pragma once
// A screen tile's size: the unit of binning and of one thread's work in the tile loop.

namespace tessera::raster {

// Width and height in pixels; an int is a square of that edge.
struct TileSize {
    int width = 64, height = 64;
    constexpr TileSize() = default;
    constexpr TileSize(int edge) : width(edge), height(edge) {}  // NOLINT(google-explicit-constructor): a square
    constexpr TileSize(int w, int h) : width(w), height(h) {}
    bool operator==(const TileSize&) const = default;
};

// What the settings accept: the binner's multiply-for-divide is exact for these sizes
// (TileDivider, tested), and a tile's scratch (an owner index per pixel, tile_visibility.hpp)
// stays at most 4 MiB per worker thread.
constexpr int kMinTileEdge = 8, kMaxTileWidth = 4096, kMaxTileHeight = 1024;
constexpr long kMaxTilePixels = 1024L * 1024L;

}  // namespace tessera::raster
