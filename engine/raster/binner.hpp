#pragma once
// Binning: every set-up triangle is appended to the list of each screen tile its bounding box
// touches. Lists keep submission order, which with a per-pixel depth test (and nothing
// order-dependent besides) is what makes the image independent of the thread count.
#include <cstdint>
#include <vector>

#include "raster/setup.hpp"

namespace tessera::raster {

struct TileGrid {
    int width = 0, height = 0;  // viewport, pixels
    int tile = 64;              // tile edge, pixels
    int cols() const { return (width + tile - 1) / tile; }
    int rows() const { return (height + tile - 1) / tile; }
    int count() const { return cols() * rows(); }
};

struct Bins {
    TileGrid grid;
    std::vector<std::vector<std::uint32_t>> tiles;  // triangle indices per tile, row-major
    std::uint64_t references = 0;                   // sum of list lengths (the binning cost)
};

Bins bin_triangles(const std::vector<SetupTriangle>& triangles, const TileGrid& grid);

}  // namespace tessera::raster
