#include "raster/binner.hpp"

namespace tessera::raster {

Bins bin_triangles(const std::vector<SetupTriangle>& triangles, const TileGrid& grid) {
    Bins bins;
    bins.grid = grid;
    bins.tiles.resize(static_cast<std::size_t>(grid.count()));
    const int cols = grid.cols();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const SetupTriangle& t = triangles[i];
        for (int ty = t.min_y / grid.tile; ty <= t.max_y / grid.tile; ++ty)
            for (int tx = t.min_x / grid.tile; tx <= t.max_x / grid.tile; ++tx) {
                bins.tiles[static_cast<std::size_t>(ty * cols + tx)].push_back(static_cast<std::uint32_t>(i));
                ++bins.references;
            }
    }
    return bins;
}

}  // namespace tessera::raster
