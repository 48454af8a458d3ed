#include "raster/setup_list.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace tessera::raster {

void SetupList::append(SetupBlock&& block) {
    if (block.triangles.empty()) return;
    if (block.triangles.size() > kMaxBlockTriangles)
        throw std::logic_error("a block of " + std::to_string(block.triangles.size()) + " set-up triangles (at most " +
                               std::to_string(kMaxBlockTriangles) + ")");
    if (blocks_.size() == kMaxBlocks)
        throw InputError("more than " + std::to_string(kMaxBlocks) + " blocks of set-up triangles: more than one frame can address");
    size_ += block.triangles.size();
    blocks_.push_back(std::move(block));
}

SetupList SetupList::of(const std::vector<SetupTriangle>& triangles, std::size_t block_size) {
    block_size = std::clamp<std::size_t>(block_size, 1, kMaxBlockTriangles);
    SetupList list;
    for (std::size_t first = 0; first < triangles.size(); first += block_size) {
        SetupBlock b;
        b.triangles.assign(triangles.data() + first, triangles.data() + std::min(triangles.size(), first + block_size));
        list.append(std::move(b));
    }
    return list;
}

}  // namespace tessera::raster
