#pragma once
// A run of one row's pixels that one triangle owns, as the G-buffer's shading phase finds them
// (tile_visibility.hpp) and the barycentrics kernel weights them (simd/coverage_wide.hpp).
#include <cstdint>

namespace tessera::raster {

struct RowRun {
    std::uint32_t index = 0;  // the triangle, as a SetupList reference
    int x = 0, count = 0;     // pixels x .. x + count - 1
    const float* corners = nullptr;  // its corner varyings (SetupList::corners)
};

}  // namespace tessera::raster
