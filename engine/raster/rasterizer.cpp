#include "raster/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "raster/clipper.hpp"
#include "raster/fixed_point.hpp"

namespace tessera::raster {
namespace {

constexpr std::size_t kChunk = 2048;  // triangles per front-end work item

// Subtracts from the three corners' values of one varying the same multiple of its period.
void rebase(float* corners, std::size_t stride, const PeriodicVarying& pv) {
    float* v[3] = {corners + pv.index, corners + stride + pv.index, corners + 2 * stride + pv.index};
    const float lo = std::min({*v[0], *v[1], *v[2]});
    if (!std::isfinite(lo)) return;
    const float shift = std::floor(lo / pv.period) * pv.period;
    for (float* p : v) *p -= shift;  // exact when |v| < 2^24: both are integers or nearby
}

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

// What one chunk of triangles sets up, appended to the rasterizer's list afterwards in order.
struct Rasterizer::ChunkOutput {
    std::vector<SetupTriangle> triangles;
    std::vector<float> varyings;
    RasterStats stats;
};

Rasterizer::Rasterizer(Viewport viewport, int tile_size, int varying_count, ThreadPool& pool, MemoryLedger* ledger)
    : viewport_(viewport), grid_{viewport.width, viewport.height, tile_size}, varying_count_(varying_count), pool_(pool),
      ledger_(ledger), held_(ledger) {}

Bins Rasterizer::bin(Reservation& memory) const {
    const std::size_t ranges = bin_ranges(triangles_.size(), pool_.thread_count());
    memory.add(ranges * static_cast<std::uint64_t>(grid_.count()) * sizeof(std::uint64_t), "the bins' count");
    BinCount count = count_bins(triangles_, grid_, ranges, &pool_);
    memory.add(count.bin_bytes(grid_), "the tiles' bins (" + std::to_string(count.references) + " references)");
    return fill_bins(triangles_, grid_, std::move(count), &pool_);
}

void Rasterizer::draw(std::uint32_t draw_id, const DrawInput& in) { draw_all({{draw_id, in}}); }

// One chunk of one draw: assemble, cull, clip and set up its triangles into `o`.
void Rasterizer::set_up_chunk(const DrawCall& call, std::size_t c, ChunkOutput& o) const {
    const DrawInput& in = call.input;
    const std::uint32_t draw_id = call.id;
    const std::size_t tri_count = in.indices.size() / 3;
    const auto nv = static_cast<std::size_t>(varying_count_);
    const ClipPlanes planes{static_cast<float>(2.0 * kGuardBandHalfExtent / viewport_.width),
                            static_cast<float>(2.0 * kGuardBandHalfExtent / viewport_.height), viewport_.reversed_depth};
    ClipScratch scratch;
    auto emit = [&](const glm::vec4* pos[3], const float* vary[3], std::uint32_t prim) {
        SetupTriangle t;
        int order[3];
        const SetupResult r = setup_triangle(*pos[0], *pos[1], *pos[2], viewport_, in.cull, in.front, t, order);
        if (r == SetupResult::ZeroArea || r == SetupResult::BackFacing) {
            ++o.stats.culled;
            return;
        }
        if (r == SetupResult::OutsideViewport) return;
        t.draw = draw_id;
        t.primitive = prim;
        t.varyings = static_cast<std::uint32_t>(o.varyings.size());
        for (int k = 0; k < 3; ++k) o.varyings.insert(o.varyings.end(), vary[order[k]], vary[order[k]] + nv);
        for (const PeriodicVarying& pv : in.periodic) rebase(o.varyings.data() + t.varyings, nv, pv);
        o.triangles.push_back(t);
    };
    const std::size_t end = std::min(tri_count, (c + 1) * kChunk);
    o.triangles.reserve(end - c * kChunk);  // one each unless clipped: no copies as they grow
    o.varyings.reserve((end - c * kChunk) * 3 * nv);
    for (std::size_t tri = c * kChunk; tri < end; ++tri) {
        ++o.stats.submitted;
        const std::uint32_t i[3] = {in.indices[3 * tri], in.indices[3 * tri + 1], in.indices[3 * tri + 2]};
        const glm::vec4* pos[3] = {&in.clip[i[0]], &in.clip[i[1]], &in.clip[i[2]]};
        if (!finite(*pos[0]) || !finite(*pos[1]) || !finite(*pos[2])) {
            ++o.stats.nonfinite;
            continue;
        }
        const float* vary[3] = {in.varyings.data() + i[0] * nv, in.varyings.data() + i[1] * nv,
                                in.varyings.data() + i[2] * nv};
        const ClipResult cls = classify(*pos[0], *pos[1], *pos[2], planes);
        if (cls == ClipResult::Outside) {
            ++o.stats.culled;
            continue;
        }
        if (cls == ClipResult::Inside) {
            emit(pos, vary, static_cast<std::uint32_t>(tri));
            continue;
        }
        ++o.stats.clipped;
        scratch.in.clear();
        scratch.varyings.clear();
        for (int k = 0; k < 3; ++k) {
            scratch.in.push_back({*pos[k], scratch.varyings.size()});
            scratch.varyings.insert(scratch.varyings.end(), vary[k], vary[k] + nv);
        }
        clip_polygon(scratch, varying_count_, planes);
        // Fan triangulation of the clipped convex polygon.
        for (std::size_t k = 1; k + 1 < scratch.in.size(); ++k) {
            const glm::vec4* fp[3] = {&scratch.in[0].clip, &scratch.in[k].clip, &scratch.in[k + 1].clip};
            const float* fv[3] = {scratch.varyings.data() + scratch.in[0].varyings,
                                  scratch.varyings.data() + scratch.in[k].varyings,
                                  scratch.varyings.data() + scratch.in[k + 1].varyings};
            emit(fp, fv, static_cast<std::uint32_t>(tri));
        }
    }
}

void Rasterizer::draw_all(const std::vector<DrawCall>& calls) {
    // Work items: every draw's chunks, in submission order, in one parallel loop, so that a
    // scene of many small draws (512 spheres of 2 000 triangles) keeps every thread busy.
    std::vector<std::pair<std::size_t, std::size_t>> items;  // (call, chunk)
    for (std::size_t d = 0; d < calls.size(); ++d) {
        const std::size_t tri_count = calls[d].input.indices.size() / 3;
        for (std::size_t c = 0; c * kChunk < tri_count; ++c) items.emplace_back(d, c);
    }
    const std::size_t chunks = items.size();
    // Each chunk reserves room for one set-up triangle per input triangle (set_up_chunk);
    // clipping can add more, counted once they are known.
    const auto nv = static_cast<std::uint64_t>(varying_count_);
    const std::uint64_t per_triangle = sizeof(SetupTriangle) + 3 * nv * sizeof(float);
    std::uint64_t submitted = 0;
    for (const DrawCall& call : calls) submitted += call.input.indices.size() / 3;
    Reservation chunk_memory(ledger_, submitted * per_triangle + chunks * (sizeof(ChunkOutput) + sizeof(items[0])),
                             "set-up triangles (" + std::to_string(submitted) + " submitted)");
    std::vector<ChunkOutput> out(chunks);
    pool_.parallel_for(chunks, [&](std::size_t k) { set_up_chunk(calls[items[k].first], items[k].second, out[k]); });
    // A chunk's vectors outgrow their reservation only through clipping. Growing once more
    // from capacity c/2 to c holds both for a moment: c + c/2 at most, beyond what was reserved.
    std::uint64_t grown = 0;
    auto growth = [](std::uint64_t reserved, std::uint64_t capacity) { return capacity > reserved ? capacity + capacity / 2 - reserved : 0; };
    for (std::size_t k = 0; k < chunks; ++k) {
        const std::uint64_t tri_count = calls[items[k].first].input.indices.size() / 3;
        const std::uint64_t tris = std::min<std::uint64_t>(kChunk, tri_count - items[k].second * kChunk);
        grown += growth(tris, out[k].triangles.capacity()) * sizeof(SetupTriangle) +
                 growth(tris * 3 * nv, out[k].varyings.capacity()) * sizeof(float);
    }
    if (grown) chunk_memory.add(grown, "clipped triangles' fans");

    // The chunks' triangles, appended in order: the offsets first, one resize, then the copies
    // in parallel (a serial append of a million triangles cost more than setting them up).
    std::vector<std::size_t> first_triangle(chunks + 1, triangles_.size()), first_varying(chunks + 1, varyings_.size());
    for (std::size_t c = 0; c < chunks; ++c) {
        const ChunkOutput& o = out[c];
        first_triangle[c + 1] = first_triangle[c] + o.triangles.size();
        first_varying[c + 1] = first_varying[c] + o.varyings.size();
        stats_.submitted += o.stats.submitted;
        stats_.culled += o.stats.culled;
        stats_.clipped += o.stats.clipped;
        stats_.nonfinite += o.stats.nonfinite;
        stats_.binned += o.triangles.size();
    }
    // A set-up triangle finds its corners' varyings by a 32-bit offset (SetupTriangle::varyings):
    // refuse a frame whose offsets would wrap (a budget of tens of GiB), rather than read the
    // wrong corners.
    if (first_varying[chunks] > UINT32_MAX || first_triangle[chunks] > UINT32_MAX)
        throw InputError(std::to_string(first_triangle[chunks]) + " set-up triangles with " + std::to_string(varying_count_) +
                         " varyings each are more than one frame can address (2^32 varying floats)");
    // The list, at its final size: the new storage is live beside the old while it moves.
    const std::uint64_t old_bytes = triangles_.capacity() * sizeof(SetupTriangle) + varyings_.capacity() * sizeof(float);
    const std::uint64_t new_bytes = std::max<std::uint64_t>(triangles_.capacity(), first_triangle[chunks]) * sizeof(SetupTriangle) +
                                    std::max<std::uint64_t>(varyings_.capacity(), first_varying[chunks]) * sizeof(float);
    if (new_bytes > old_bytes) {
        held_.add(new_bytes, "the set-up triangle list (" + std::to_string(first_triangle[chunks]) + " triangles)");
        triangles_.reserve(first_triangle[chunks]);
        varyings_.reserve(first_varying[chunks]);
        held_.release(old_bytes);
    }
    triangles_.resize(first_triangle[chunks]);
    varyings_.resize(first_varying[chunks]);
    pool_.parallel_for(chunks, [&](std::size_t c) {
        const ChunkOutput& o = out[c];
        const auto base = static_cast<std::uint32_t>(first_varying[c]);
        SetupTriangle* t = triangles_.data() + first_triangle[c];
        for (std::size_t k = 0; k < o.triangles.size(); ++k) {
            t[k] = o.triangles[k];
            t[k].varyings += base;
        }
        std::copy(o.varyings.begin(), o.varyings.end(), varyings_.begin() + static_cast<std::ptrdiff_t>(first_varying[c]));
    });
}

}  // namespace tessera::raster
