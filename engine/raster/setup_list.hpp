#pragma once
// The frame's set-up triangles, kept in the blocks the front end's work items wrote them to,
// in submission order. No block is copied into one list: a concatenated copy held every
// triangle twice at the moment it was made (on the 1 M-triangle grid, 85 MiB beside 202 MiB).
// A triangle is named by one 32-bit reference, block << kIndexBits | index in the block, so
// references still order as submission order, which binning keeps (binner.hpp).
//
// A triangle's corner varyings are not copied into its block unless the clipper made its
// corners: the others are read, when a tile shades the triangle, from its draw's vertex
// outputs by index (corners()), as a GPU's attribute fetch reads them. On the 1 M-triangle
// grid the copies were 72 bytes per kept triangle, written twice (scratch, then block) and
// read back from 35 MiB of blocks (docs/performance.md, step 28).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/trivial_array.hpp"
#include "raster/setup.hpp"

namespace tessera::raster {

// A varying that may be shifted per triangle by a whole multiple of `period` without changing
// what it means: texture coordinates under REPEAT (period 1) or MIRRORED_REPEAT (period 2).
// Shifting each triangle's values near zero before interpolation keeps their fraction exact
// when they are huge (uv ~ 10^7, where a float has no fractional bits left).
struct PeriodicVarying {
    int index = 0;
    float period = 1.0f;
};

// Subtracts from the three corners' values (`stride` floats apart) of each periodic varying
// the same multiple of its period, the one that brings the smallest of them into [0, period).
void rebase_periodic(float* corners, std::size_t stride, std::span<const PeriodicVarying> periodic);

// One draw's vertex outputs, which its unclipped triangles' corners are read from: they are
// the caller's arrays (DrawInput), and must outlive the tiles' work (Rasterizer::execute).
struct CornerSource {
    const float* varyings = nullptr;       // varying_count floats per vertex
    const std::uint32_t* indices = nullptr;  // 3 per triangle: SetupTriangle::primitive's are 3 p .. 3 p + 2
    std::vector<PeriodicVarying> periodic;
};

// SetupTriangle::corners: a clipped fan triangle's is kClippedCorners | the offset of its corners
// in its block's varyings; another's is its draw's source, | kSwappedCorners where setup
// swapped corners 1 and 2 to make the area positive (setup_triangle's `order`).
constexpr std::uint32_t kClippedCorners = 1u << 31;
constexpr std::uint32_t kSwappedCorners = 1u << 30;
constexpr std::uint32_t kMaxCornerSources = kSwappedCorners;

// One work item's triangles. They lie in one of the list's slabs (adopt), where the front end
// set them up in place, one item after another: no copy into a block of their own, which was
// 4 % of the 1 M-triangle grid's G-buffer (docs/performance.md, step 36).
struct SetupBlock {
    std::span<const SetupTriangle> triangles;
    TrivialArray<float> varyings;  // clipped triangles' corners (SetupTriangle::corners)
};

class SetupList {
public:
    // A work item sets up at most 2048 triangles and the clipper makes at most 8 of one
    // (clipper.hpp: kMaxFanTriangles), so a block holds at most 2^14; one bit more to spare.
    // That leaves 2^17 blocks: 268 M submitted triangles a frame.
    static constexpr int kIndexBits = 15;
    static constexpr std::size_t kMaxBlockTriangles = std::size_t{1} << kIndexBits;
    static constexpr std::size_t kMaxBlocks = std::size_t{1} << (32 - kIndexBits);

    // Appends a block (an empty one is dropped); throws InputError past kMaxBlocks. Its
    // triangles must be in a slab the list holds, or will hold before it is read.
    // `maker` is the pool's thread that set it up, whose core's cache holds it (binner.hpp).
    void append(SetupBlock&& block, unsigned maker = 0);
    void reserve(std::size_t blocks) { blocks_.reserve(blocks), makers_.reserve(blocks); }
    std::size_t capacity() const { return blocks_.capacity(); }
    // Takes over storage that blocks' triangles lie in.
    void adopt(TrivialArray<SetupTriangle>&& slab) { slabs_.push_back(std::move(slab)); }
    void reserve_slabs(std::size_t n) { slabs_.reserve(n); }
    std::size_t slabs() const { return slabs_.size(); }
    std::size_t slab_capacity() const { return slabs_.capacity(); }

    std::size_t blocks() const { return blocks_.size(); }
    const SetupBlock& block(std::size_t b) const { return blocks_[b]; }
    unsigned maker(std::size_t b) const { return makers_[b]; }
    std::size_t size() const { return size_; }  // triangles in all blocks

    static std::uint32_t reference(std::size_t block, std::size_t index) {
        return static_cast<std::uint32_t>(block << kIndexBits | index);
    }
    const SetupTriangle& triangle(std::uint32_t ref) const {
        return blocks_[ref >> kIndexBits].triangles[ref & (kMaxBlockTriangles - 1)];
    }
    // The varyings per corner (what corners() gives 3 of), and the draws' vertex outputs
    // (add_source returns the index SetupTriangle::corners names; throws InputError past
    // kMaxCornerSources).
    void set_varying_count(int count) { varying_count_ = static_cast<std::size_t>(count); }
    int varying_count() const { return static_cast<int>(varying_count_); }
    std::uint32_t add_source(CornerSource source);
    std::size_t sources() const { return sources_.size(); }
    std::size_t source_capacity() const { return sources_.capacity(); }
    void reserve_sources(std::size_t n) { sources_.reserve(n); }

    // Triangle `ref`'s corner varyings (3 x count floats, set-up order); t is triangle(ref).
    // A clipped triangle's are in its block; another's are gathered into `scratch` (room for 3
    // x count floats) from its draw's vertices and rebased there, as setup rebases a clipped
    // one's, and the pointer is to scratch.
    const float* corners(std::uint32_t ref, const SetupTriangle& t, float* scratch) const {
        if (t.corners & kClippedCorners) return blocks_[ref >> kIndexBits].varyings.data() + (t.corners & ~kClippedCorners);
        if (varying_count_ != 0) gather_corners(t, scratch);
        return scratch;
    }

    // Triangles that carry no varyings, in blocks of `block_size` (tests and benchmarks), block
    // b made by thread (5 b + b / 3) % makers, as a pool's stealing scatters them.
    static SetupList of(const std::vector<SetupTriangle>& triangles, std::size_t block_size = kMaxBlockTriangles, unsigned makers = 1);

private:
    void gather_corners(const SetupTriangle& t, float* out) const;

    std::vector<TrivialArray<SetupTriangle>> slabs_;
    std::vector<SetupBlock> blocks_;
    // (Beside the blocks, not in them: a 48-byte SetupBlock made the tiles' lookups of the
    // 1 M-triangle grid's G-buffer 1.12x as long on 1 thread.)
    std::vector<unsigned> makers_;
    std::size_t size_ = 0;
    std::size_t varying_count_ = 0;
    std::vector<CornerSource> sources_;
};

}  // namespace tessera::raster
