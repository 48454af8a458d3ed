#include "raster/setup_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace tessera::raster {

void SetupList::append(SetupBlock&& block, unsigned maker) {
    if (block.triangles.empty()) return;
    if (block.triangles.size() > kMaxBlockTriangles)
        throw std::logic_error("a block of " + std::to_string(block.triangles.size()) + " set-up triangles (at most " +
                               std::to_string(kMaxBlockTriangles) + ")");
    if (blocks_.size() == kMaxBlocks)
        throw InputError("more than " + std::to_string(kMaxBlocks) + " blocks of set-up triangles: more than one frame can address");
    size_ += block.triangles.size();
    blocks_.push_back(std::move(block));
    makers_.push_back(maker);
}

void rebase_periodic(float* corners, std::size_t stride, std::span<const PeriodicVarying> periodic) {
    for (const PeriodicVarying& pv : periodic) {
        float* v[3] = {corners + pv.index, corners + stride + pv.index, corners + 2 * stride + pv.index};
        const float lo = std::min({*v[0], *v[1], *v[2]});
        if (!std::isfinite(lo)) continue;
        const float shift = std::floor(lo / pv.period) * pv.period;
        for (float* p : v) *p -= shift;  // exact when |v| < 2^24: both are integers or nearby
    }
}

std::uint32_t SetupList::add_source(CornerSource source) {
    if (sources_.size() == kMaxCornerSources)
        throw InputError("more than " + std::to_string(kMaxCornerSources) + " draws in one frame");
    sources_.push_back(std::move(source));
    return static_cast<std::uint32_t>(sources_.size() - 1);
}

void SetupList::gather_corners(const SetupTriangle& t, float* out) const {
    const CornerSource& s = sources_[t.corners & ~kSwappedCorners];
    const std::uint32_t* i = s.indices + 3 * std::size_t{t.primitive};
    const bool swapped = (t.corners & kSwappedCorners) != 0;
    const std::uint32_t vertex[3] = {i[0], swapped ? i[2] : i[1], swapped ? i[1] : i[2]};
    const std::size_t nv = varying_count_;
    for (int k = 0; k < 3; ++k) std::memcpy(out + static_cast<std::size_t>(k) * nv, s.varyings + std::size_t{vertex[k]} * nv, nv * sizeof(float));
    rebase_periodic(out, nv, s.periodic);
}

SetupList SetupList::of(const std::vector<SetupTriangle>& triangles, std::size_t block_size, unsigned makers) {
    block_size = std::clamp<std::size_t>(block_size, 1, kMaxBlockTriangles);
    SetupList list;
    TrivialArray<SetupTriangle> slab;
    slab.assign(triangles.data(), triangles.data() + triangles.size());
    makers = std::max(makers, 1u);
    for (std::size_t first = 0, b = 0; first < triangles.size(); first += block_size, ++b)
        list.append({{slab.data() + first, std::min(triangles.size(), first + block_size) - first}, {}},
                    static_cast<unsigned>((5 * b + b / 3) % makers));
    list.adopt(std::move(slab));
    return list;
}

}  // namespace tessera::raster
