#pragma once
// The frame's set-up triangles, kept in the blocks the front end's work items wrote them to,
// in submission order. No block is copied into one list: a concatenated copy held every
// triangle twice at the moment it was made (on the 1 M-triangle grid, 85 MiB beside 202 MiB).
// A triangle is named by one 32-bit reference, block << kIndexBits | index in the block, so
// references still order as submission order, which binning keeps (binner.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/trivial_array.hpp"
#include "raster/setup.hpp"

namespace tessera::raster {

struct SetupBlock {
    TrivialArray<SetupTriangle> triangles;
    TrivialArray<float> varyings;  // SetupTriangle::varyings is an offset into these
};

class SetupList {
public:
    // A work item sets up at most 2048 triangles and the clipper makes at most 8 of one
    // (clipper.hpp: kMaxFanTriangles), so a block holds at most 2^14; one bit more to spare.
    // That leaves 2^17 blocks: 268 M submitted triangles a frame.
    static constexpr int kIndexBits = 15;
    static constexpr std::size_t kMaxBlockTriangles = std::size_t{1} << kIndexBits;
    static constexpr std::size_t kMaxBlocks = std::size_t{1} << (32 - kIndexBits);

    // Appends a block (an empty one is dropped); throws InputError past kMaxBlocks.
    void append(SetupBlock&& block);
    void reserve(std::size_t blocks) { blocks_.reserve(blocks); }
    std::size_t capacity() const { return blocks_.capacity(); }

    std::size_t blocks() const { return blocks_.size(); }
    const SetupBlock& block(std::size_t b) const { return blocks_[b]; }
    std::size_t size() const { return size_; }  // triangles in all blocks

    static std::uint32_t reference(std::size_t block, std::size_t index) {
        return static_cast<std::uint32_t>(block << kIndexBits | index);
    }
    const SetupTriangle& triangle(std::uint32_t ref) const {
        return blocks_[ref >> kIndexBits].triangles[ref & (kMaxBlockTriangles - 1)];
    }
    // Triangle `ref`'s corner varyings (3 x count floats, set-up order); t is triangle(ref).
    const float* corners(std::uint32_t ref, const SetupTriangle& t) const {
        return blocks_[ref >> kIndexBits].varyings.data() + t.varyings;
    }

    // Triangles that carry no varyings, in blocks of `block_size` (tests and benchmarks).
    static SetupList of(const std::vector<SetupTriangle>& triangles, std::size_t block_size = kMaxBlockTriangles);

private:
    std::vector<SetupBlock> blocks_;
    std::size_t size_ = 0;
};

}  // namespace tessera::raster
