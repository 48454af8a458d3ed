#include "raster/rasterizer.hpp"

#include <algorithm>
#include <deque>
#include <memory>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "raster/clipper.hpp"
#include "raster/corner_batch.hpp"
#include "raster/fixed_point.hpp"
#include "raster/setup_batch.hpp"

namespace tessera::raster {
namespace {

constexpr std::size_t kChunk = Rasterizer::kItemTriangles;

// Triangles [first, end) of one draw call; a work item is one or more segments, of 2048
// triangles in all (fewer at the end), so a scene of many small draws makes few blocks.
struct Segment {
    std::size_t call, first, end;
};

struct WorkItems {
    std::vector<Segment> segments;
    std::vector<std::size_t> first{0};  // item k is segments [first[k], first[k + 1])
    std::size_t count() const { return first.size() - 1; }
};

// Every draw's triangles, in submission order, cut into work items of kChunk triangles.
WorkItems plan_items(const std::vector<DrawCall>& calls) {
    WorkItems w;
    std::size_t room = 0;
    for (std::size_t d = 0; d < calls.size(); ++d) {
        const std::size_t tri_count = calls[d].input.indices.size() / 3;
        for (std::size_t first = 0; first < tri_count;) {
            if (room == 0) {
                if (!w.segments.empty()) w.first.push_back(w.segments.size());
                room = kChunk;
            }
            const std::size_t take = std::min(room, tri_count - first);
            w.segments.push_back({d, first, first + take});
            first += take, room -= take;
        }
    }
    if (!w.segments.empty()) w.first.push_back(w.segments.size());
    return w;
}

// `order` as given, or the calls' own order where it is empty.
std::vector<std::uint32_t> take_order(std::size_t calls, std::span<const std::uint32_t> order) {
    std::vector<std::uint32_t> o(order.begin(), order.end());
    if (o.empty()) {
        o.resize(calls);
        for (std::size_t c = 0; c < calls; ++c) o[c] = static_cast<std::uint32_t>(c);
    }
    std::vector<char> seen(calls, 0);
    for (const std::uint32_t c : o)
        if (c >= calls || seen[c]++) throw std::invalid_argument("draw_all: `order` must name every call once");
    if (o.size() != calls) throw std::invalid_argument("draw_all: `order` must name every call once");
    return o;
}

// The items in the order the threads take them: by their first draw's place in `order`, in
// submission order among those of one draw.
std::vector<std::size_t> items_in_order(const WorkItems& plan, const std::vector<std::uint32_t>& order) {
    std::vector<std::uint32_t> rank(order.size());
    for (std::size_t s = 0; s < order.size(); ++s) rank[order[s]] = static_cast<std::uint32_t>(s);
    std::vector<std::size_t> run(plan.count());
    for (std::size_t item = 0; item < run.size(); ++item) run[item] = item;
    std::stable_sort(run.begin(), run.end(), [&](std::size_t a, std::size_t b) {
        return rank[plan.segments[plan.first[a]].call] < rank[plan.segments[plan.first[b]].call];
    });
    return run;
}

// Triangles per slab (SetupList::adopt): 2.5 MiB. A worker starts a new one when the one it
// fills has less room than an item's unclipped triangles, so a slab wastes at most kChunk
// (6 %), and each worker's last one what it did not fill.
constexpr std::size_t kSlab = 16 * kChunk;

}  // namespace

// One worker's state across the items it takes: the slab it sets triangles up into, in place,
// item after item, and the slabs it has filled; the current item's clipped corners; its
// counts; and the reservations of the slabs and of the corners' scratch.
struct Rasterizer::Worker {
    explicit Worker(MemoryLedger* ledger) : kept(ledger), scratch_memory(ledger) {}
    // Starts a slab of `capacity` triangles, reserved before it is allocated, and moves the
    // current item's triangles so far into it (only clipping fans make an item outgrow the
    // room it was started with); the slab it leaves is kept if it holds earlier items.
    void new_slab(std::size_t capacity) {
        kept.add(heap_bytes(capacity * sizeof(SetupTriangle)), "set-up triangles (kept)");
        TrivialArray<SetupTriangle> next;
        next.reserve(capacity);
        const std::size_t n = slab.size() - item;
        if (n != 0) std::memcpy(next.extend(n), slab.data() + item, n * sizeof(SetupTriangle));
        slab.truncate(item);
        finish_slab();
        slab = std::move(next), item = 0;
    }
    // Keeps the slab if it holds triangles, or releases its reservation.
    void finish_slab() {
        if (!slab.empty()) slabs.push_back(std::move(slab));
        else if (slab.capacity() != 0) kept.release(heap_bytes(slab.capacity() * sizeof(SetupTriangle)));
        slab = {};
    }
    // Room in the corners' scratch for `floats`, reserved before it is allocated.
    void grow_corners(std::size_t floats) {
        const std::uint64_t before = heap_bytes(varyings.capacity() * sizeof(float));
        scratch_memory.add(heap_bytes(floats * sizeof(float)), "the set-up scratch blocks");
        varyings.reserve(floats);
        scratch_memory.release(before);
    }
    TrivialArray<SetupTriangle> slab;
    std::size_t item = 0;  // where the current item's triangles start in the slab
    std::vector<TrivialArray<SetupTriangle>> slabs;
    TrivialArray<float> varyings;
    ClipScratch clip;
    RasterStats stats;
    Reservation kept, scratch_memory;
};

Rasterizer::Rasterizer(Viewport viewport, TileSize tile, int varying_count, ThreadPool& pool, MemoryLedger* ledger)
    : viewport_(viewport), grid_{viewport.width, viewport.height, tile}, pool_(pool),
      ledger_(ledger), held_(ledger) {
    triangles_.set_varying_count(varying_count);
}

Bins Rasterizer::bin(Reservation& memory) const {
    const std::size_t ranges = bin_ranges(triangles_, pool_.thread_count(), static_cast<std::size_t>(grid_.count()));
    memory.add(ranges * (static_cast<std::uint64_t>(grid_.count()) * sizeof(std::uint64_t) + 2 * sizeof(std::size_t) + sizeof(unsigned)),
               "the bins' count");
    BinCount count = count_bins(triangles_, grid_, ranges, &pool_);
    memory.add(count.bin_bytes(grid_), "the tiles' bins (" + std::to_string(count.references) + " references)");
    return fill_bins(triangles_, grid_, std::move(count), &pool_);
}

void Rasterizer::draw(std::uint32_t draw_id, const DrawInput& input) { draw_all({{draw_id, input}}); }

// One segment of one draw: assemble, cull, clip and set up its triangles into the worker's
// slab.
void Rasterizer::set_up_segment(const DrawCall& call, std::uint32_t source, std::size_t first, std::size_t end, const Outcode* codes,
                                const WindowVertex* window, Worker& w) const {
    const DrawInput& in = call.input;
    const auto nv = static_cast<std::size_t>(triangles_.varying_count());
    const ClipPlanes planes = clip_planes();
    TrivialArray<SetupTriangle>& o = w.slab;
    ClipScratch& polygon = w.clip;
    // Room for n more triangles past the slab's end, where setup writes them in place (set up
    // on the stack and then copied, the copy's 16-byte loads waited on setup's narrower stores
    // of the same bytes, a store-forwarding stall: docs/performance.md, step 30). Only clipping
    // fans outgrow the room an item starts with: the item moves to a new slab.
    auto room = [&](std::size_t n) -> SetupTriangle* {
        if (o.size() + n > o.capacity()) w.new_slab(std::max(kSlab, 2 * (o.size() - w.item + n)));
        return o.data() + o.size();
    };
    // The triangles inside every clip plane are set up kSetupBatch at a time, on lanes where the
    // frame has an instruction set (setup_batch.hpp). A clipped triangle waits for the batch
    // before it, so that the kept triangles stay in the draw's order.
    SetupBatch batch;
    batch.window = window, batch.indices = in.indices.data();
    batch.viewport = viewport_, batch.cull = in.cull, batch.front = in.front;
    batch.draw = call.id, batch.source = source;
    // (The batch's count in a local: the stores of its primitives, unsigned, may alias an int.)
    int count = 0;
    auto flush = [&] {
        if (count == 0) return;
        batch.count = count;
        const SetupBatchCount n = set_up_batch(setup_isa_, batch, room(static_cast<std::size_t>(count)));
        o.extend(static_cast<std::size_t>(n.kept));
        w.stats.culled += static_cast<std::uint64_t>(n.culled);
        count = 0;
    };
    int order[3];
    const std::uint32_t* const indices = in.indices.data();
    w.stats.submitted += end - first;
    for (std::size_t tri = first; tri < end; ++tri) {
        const std::uint32_t* const i = indices + 3 * tri;
        const Outcode code[3] = {codes[i[0]], codes[i[1]], codes[i[2]]};
        const Outcode any = code[0] | code[1] | code[2];
        const ClipResult cls = classify(code[0], code[1], code[2]);
        // Most triangles first, by one branch: inside every clip plane, every corner finite and
        // snappable.
        if (cls == ClipResult::Inside && !(any & (kNonFiniteBit | kUnsnappableBit))) [[likely]] {
            batch.primitives[count++] = static_cast<std::uint32_t>(tri);
            if (count == kSetupBatch) flush();
            continue;
        }
        if (any & kNonFiniteBit) {
            ++w.stats.nonfinite;
            continue;
        }
        // Outside, or inside with a corner that cannot be snapped, which setup_triangle from
        // clip space calls zero area.
        if (cls != ClipResult::Clipped) {
            ++w.stats.culled;
            continue;
        }
        flush();
        ++w.stats.clipped;
        polygon.in.clear();
        polygon.varyings.clear();
        for (int k = 0; k < 3; ++k) {
            polygon.in.push_back({in.clip[i[k]], polygon.varyings.size()});
            const float* vary = in.varyings.data() + i[k] * nv;
            polygon.varyings.insert(polygon.varyings.end(), vary, vary + nv);
        }
        clip_polygon(polygon, triangles_.varying_count(), planes);
        // Fan triangulation of the clipped convex polygon; its new corners are set up from clip
        // space, one at a time, and copied into the block (setup_list.hpp).
        for (std::size_t k = 1; k + 1 < polygon.in.size(); ++k) {
            const std::size_t fan[3] = {0, k, k + 1};
            SetupTriangle& t = *room(1);
            const SetupResult setup = setup_triangle(polygon.in[0].clip, polygon.in[k].clip, polygon.in[k + 1].clip, viewport_, in.cull,
                                                     in.front, t, order);
            if (setup == SetupResult::ZeroArea || setup == SetupResult::BackFacing) ++w.stats.culled;
            if (setup != SetupResult::Ok) continue;
            t.draw = call.id;
            t.primitive = static_cast<std::uint32_t>(tri);
            // (Grows the corners only: the triangles stay where they are, and `t` with them.)
            if (w.varyings.size() + 3 * nv > w.varyings.capacity())
                w.grow_corners(std::max<std::size_t>(2 * w.varyings.capacity(), 64 * 3 * nv));
            t.corners = kClippedCorners | static_cast<std::uint32_t>(w.varyings.size());
            float* corners = w.varyings.extend(3 * nv);
            for (int c = 0; c < 3; ++c) {
                const float* from = polygon.varyings.data() + polygon.in[fan[order[c]]].varyings;
                for (std::size_t j = 0; j < nv; ++j) corners[static_cast<std::size_t>(c) * nv + j] = from[j];
            }
            rebase_periodic(corners, nv, in.periodic);
            o.extend(1);
        }
    }
    flush();
}

// What the front end computes once per vertex of a draw, before any triangle: the vertex's
// outcode, and where it is inside every clip plane, its window vertex. Setup reads a triangle's
// three corners from these instead of dividing and snapping each corner again (a vertex of a
// closed mesh belongs to about six triangles).
void Rasterizer::compute_corners(const std::vector<DrawCall>& calls, std::span<const std::uint32_t> order,
                                 const std::vector<std::size_t>& first_vertex, Outcode* codes, WindowVertex* window) const {
    constexpr std::size_t kVertexRun = 8192;
    const std::size_t vertices = first_vertex.back();
    pool_.parallel_for((vertices + kVertexRun - 1) / kVertexRun, [&](std::size_t r) {
        const std::size_t end = std::min(vertices, (r + 1) * kVertexRun);
        std::size_t v = r * kVertexRun;
        std::size_t d = static_cast<std::size_t>(std::upper_bound(first_vertex.begin(), first_vertex.end(), v) - first_vertex.begin()) - 1;
        // The run's vertices of each draw it meets, on lanes where the frame has an instruction set.
        while (v < end) {
            while (v >= first_vertex[d + 1]) ++d;  // (past draws without vertices)
            const std::size_t stop = std::min(end, first_vertex[d + 1]);
            const glm::vec4* clip = calls[order[d]].input.clip.data() + (v - first_vertex[d]);
            set_up_corners(setup_isa_, {clip, stop - v, clip_planes(), viewport_, codes + v, window + v});
            v = stop;
        }
    });
}

void Rasterizer::draw_all(const std::vector<DrawCall>& calls, std::span<const std::uint32_t> order_given) {
    // Work items of kChunk triangles, every draw's in submission order, in one parallel loop,
    // so that a scene of many small draws (512 spheres of 2 000 triangles) keeps every thread
    // busy and makes few blocks.
    static_assert(kChunk * kMaxFanTriangles <= SetupList::kMaxBlockTriangles);
    const WorkItems plan = plan_items(calls);
    const std::size_t items = plan.count();
    if (items == 0) return;
    if (triangles_.blocks() + items > SetupList::kMaxBlocks)
        throw InputError(std::to_string(triangles_.blocks() + items) + " blocks of " + std::to_string(kChunk) +
                         " triangles are more than one frame can address (" + std::to_string(SetupList::kMaxBlocks) + ")");

    // Each worker sets its items up in place in a slab, one after another, and each item's
    // block is where its kept triangles lie there (SetupBlock); so the frame holds the kept
    // triangles and the slabs' unfilled ends, not one per submitted triangle (on the 1 M-
    // triangle grid, 52 % are culled), and copies none of them. (Before step 36 each item was
    // set up in a scratch block and its kept triangles copied into a block of their own; shrinking
    // that block in place with realloc instead had left the heap fragmented: 259 MiB of private
    // memory on the 1 M-triangle grid, against 175 MiB with the copy. Slabs are all one size.)
    const std::size_t workers = std::max(1u, pool_.thread_count());  // (one per thread: any thread may take an item)
    // (A worker starts at most one slab before an item and one inside it; a vector holds at
    // most twice what it has.)
    const std::size_t most_slabs = 2 * items + workers;
    Reservation bookkeeping(ledger_, items * sizeof(SetupBlock) + plan.segments.capacity() * sizeof(Segment) +
                                         plan.first.capacity() * sizeof(std::size_t) + workers * sizeof(Worker) +
                                         2 * most_slabs * sizeof(TrivialArray<SetupTriangle>) + items * (sizeof(std::size_t) + sizeof(unsigned)) +
                                         calls.size() * (3 * sizeof(std::uint32_t) + 2 * sizeof(std::size_t) + 1),
                            "the front end's work items (" + std::to_string(items) + ")");
    if (triangles_.capacity() < triangles_.blocks() + items) {
        held_.add((triangles_.blocks() + items) * (sizeof(SetupBlock) + sizeof(unsigned)), "the set-up list's blocks");
        triangles_.reserve(triangles_.blocks() + items);
    }
    if (triangles_.slab_capacity() < triangles_.slabs() + most_slabs) {
        held_.add((triangles_.slabs() + most_slabs) * sizeof(TrivialArray<SetupTriangle>), "the set-up list's blocks");
        triangles_.reserve_slabs(triangles_.slabs() + most_slabs);
    }
    // Each draw's vertex outputs, which its unclipped triangles' corners are fetched from.
    std::vector<std::uint32_t> source(calls.size());
    if (const std::size_t need = triangles_.sources() + calls.size(); need > triangles_.source_capacity()) {
        const std::size_t cap = std::max(need, 2 * triangles_.source_capacity());
        held_.add((cap - triangles_.source_capacity()) * sizeof(CornerSource), "the draws' corner sources");
        triangles_.reserve_sources(cap);
    }
    for (std::size_t d = 0; d < calls.size(); ++d) {
        const DrawInput& in = calls[d].input;
        held_.add(in.periodic.size() * sizeof(PeriodicVarying), "the draws' corner sources");
        source[d] = triangles_.add_source({in.varyings.data(), in.indices.data(), in.periodic});
    }
    // Every draw's vertices first: outcodes and window vertices, in parallel over runs of
    // vertices, the draws laid out in `order`, so that thread k makes about the k-th part of it.
    const std::vector<std::uint32_t> order = take_order(calls.size(), order_given);
    std::vector<std::size_t> first_vertex(calls.size() + 1, 0), vertex_base(calls.size());
    for (std::size_t s = 0; s < calls.size(); ++s) {
        vertex_base[order[s]] = first_vertex[s];
        first_vertex[s + 1] = first_vertex[s] + calls[order[s]].input.clip.size();
    }
    const std::size_t vertices = first_vertex.back();
    Reservation vertex_memory(ledger_, vertices * (sizeof(Outcode) + sizeof(WindowVertex)),
                              "the window vertices (" + std::to_string(vertices) + ")");
    // (Left uninitialised: compute_corners writes every code, and every window vertex that is read.)
    const std::unique_ptr<Outcode[]> codes = std::make_unique_for_overwrite<Outcode[]>(vertices);
    const std::unique_ptr<WindowVertex[]> window = std::make_unique_for_overwrite<WindowVertex[]>(vertices);
    compute_corners(calls, order, first_vertex, codes.get(), window.get());

    std::deque<Worker> worker;  // (a Reservation does not move)
    // A slab of room for every item left, up to kSlab: no more than the frame can fill.
    const auto slab_for = [&](std::size_t items_left) { return std::clamp(items_left * kChunk, kChunk, kSlab); };
    // Every worker's first slab is reserved here, before any triangle is set up, so that a
    // budget too small for it is refused at the same reservation whichever worker starts first.
    for (std::size_t k = 0; k < workers; ++k) {
        worker.emplace_back(ledger_);
        worker.back().new_slab(slab_for((items + workers - 1) / workers));
    }
    std::vector<SetupBlock> out(items);
    std::vector<unsigned> maker(items, 0);  // (the thread that set each item up: binning reads its triangles there)
    // Item by item, in `order` of their first draws, thread k's slice first (ThreadPool).
    // compute_corners cut the same draws, in the same order, into as many slices, so thread k
    // sets up about the triangles whose window vertices it made, and reads them from its own
    // core's cache: a line another core wrote took 2.5-3x as long to read on this machine
    // (docs/performance.md, step 49). Each item's block is out[item] whoever sets it up.
    const std::vector<std::size_t> run = items_in_order(plan, order);
    pool_.parallel_for(items, [&](std::size_t next, unsigned thread) {
        const std::size_t item = run[next];
        Worker& w = worker[thread];
        w.item = w.slab.size();  // (before new_slab, which moves the item's triangles: none yet)
        if (w.slab.capacity() - w.slab.size() < kChunk) w.new_slab(slab_for(items - next));
        w.varyings.clear();
        for (std::size_t s = plan.first[item]; s < plan.first[item + 1]; ++s) {
            const Segment& seg = plan.segments[s];
            set_up_segment(calls[seg.call], source[seg.call], seg.first, seg.end, codes.get() + vertex_base[seg.call],
                           window.get() + vertex_base[seg.call], w);
        }
        if (w.slab.size() == w.item) return;
        // (Where the item ends up: clipping may have moved it to a new slab.)
        out[item].triangles = {w.slab.data() + w.item, w.slab.size() - w.item};
        maker[item] = thread;
        if (!w.varyings.empty()) {
            w.kept.add(heap_bytes(w.varyings.size() * sizeof(float)), "set-up triangles (kept)");
            out[item].varyings.assign(w.varyings.begin(), w.varyings.end());
        }
    });
    // (Counts are sums, so which worker took which item does not change them.)
    for (Worker& w : worker) {
        w.finish_slab();
        w.varyings = {};
        w.scratch_memory.release(UINT64_MAX);
        for (TrivialArray<SetupTriangle>& slab : w.slabs) triangles_.adopt(std::move(slab));
        held_.absorb(w.kept);
        stats_.submitted += w.stats.submitted;
        stats_.culled += w.stats.culled;
        stats_.clipped += w.stats.clipped;
        stats_.nonfinite += w.stats.nonfinite;
    }
    for (std::size_t item = 0; item < items; ++item) {
        stats_.binned += out[item].triangles.size();
        triangles_.append(std::move(out[item]), maker[item]);
    }
}

}  // namespace tessera::raster
