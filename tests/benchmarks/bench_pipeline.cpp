// Google Benchmark micro-benchmarks of the pipeline's stages on the Cornell box. They measure;
// they assert nothing. Run: build/release/tests/tessera_benchmarks [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <algorithm>
#include <thread>
#include <vector>
#include <cstring>
#include <limits>

#include "simd/dispatch.hpp"

#include "pipeline/renderer.hpp"
#include "raster/binner.hpp"
#include "raster/rasterizer.hpp"
#include "raster/setup.hpp"
#include "raster/tile_raster.hpp"
#include "core/allocator.hpp"
#include "core/rng.hpp"
#include "scene/cornell.hpp"
#include "shaders_cpp/blur.hpp"
#include "shaders_cpp/ssao.hpp"

namespace {

using namespace tessera;

RenderSettings settings(unsigned threads) {
    RenderSettings s;
    s.width = 1280;
    s.height = 720;
    s.threads = threads;
    return s;
}

void BM_Frame(benchmark::State& state) {
    const Scene scene = make_cornell_box();
    const RenderSettings s = settings(static_cast<unsigned>(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(render_frame(scene, s));
}
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_GBufferOnly(benchmark::State& state) {
    const Scene scene = make_cornell_box();
    RenderSettings s = settings(static_cast<unsigned>(state.range(0)));
    s.outputs = {"position", "normal", "albedo"};
    for (auto _ : state) benchmark::DoNotOptimize(render_frame(scene, s));
}
BENCHMARK(BM_GBufferOnly)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_TriangleSetup(benchmark::State& state) {
    const glm::vec4 a(-0.5f, -0.5f, 0.2f, 1.0f), b(0.5f, -0.4f, 0.3f, 1.0f), c(0.1f, 0.6f, 0.1f, 1.0f);
    raster::SetupTriangle t;
    int order[3];
    for (auto _ : state) {
        benchmark::DoNotOptimize(raster::setup_triangle(a, b, c, {1280, 720}, raster::CullMode::Back, raster::FrontFace::CounterClockwise, t, order));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_TriangleSetup);

// Random small triangles over a 1280x720 viewport, set up once.
std::vector<raster::SetupTriangle> random_triangles(int count, float size) {
    Pcg32 rng(5);
    std::vector<raster::SetupTriangle> tris;
    while (static_cast<int>(tris.size()) < count) {
        const glm::vec2 c(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1);
        auto v = [&] { return glm::vec4(c.x + (rng.next_float() - 0.5f) * size, c.y + (rng.next_float() - 0.5f) * size, 0.5f, 1.0f); };
        raster::SetupTriangle t;
        int order[3];
        if (raster::setup_triangle(v(), v(), v(), {1280, 720}, raster::CullMode::None, raster::FrontFace::CounterClockwise, t, order) == raster::SetupResult::Ok) {
            t.corners = 0;
            t.draw = 0;
            t.primitive = static_cast<std::uint32_t>(tris.size());
            tris.push_back(t);
        }
    }
    return tris;
}

// The front end on one thread, as the G-buffer runs it: a grid mesh of small triangles (two per
// 4x4-pixel cell of 1280x720, 6 varyings per vertex, as the G-buffer's), every vertex's outcode
// and window position, every triangle classified and set up, then binned (counted and filled).
// Items: triangles submitted.
void BM_SetupAndBinning(benchmark::State& state) {
    const int cell = static_cast<int>(state.range(0)), cols = 1280 / cell, rows = 720 / cell, nv = 6;
    std::vector<glm::vec4> clip;
    std::vector<float> varyings;
    std::vector<std::uint32_t> indices;
    for (int y = 0; y <= rows; ++y)
        for (int x = 0; x <= cols; ++x) {
            clip.emplace_back(2.0f * static_cast<float>(x) / static_cast<float>(cols) - 1.0f, 1.0f - 2.0f * static_cast<float>(y) / static_cast<float>(rows), 0.5f, 1.0f);
            for (int k = 0; k < nv; ++k) varyings.push_back(static_cast<float>(k));
        }
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
            const auto v = static_cast<std::uint32_t>(y * (cols + 1) + x), below = v + static_cast<std::uint32_t>(cols + 1);
            indices.insert(indices.end(), {v, below, v + 1, v + 1, below, below + 1});  // counter-clockwise in NDC
        }
    keep_freed_memory_for_reuse();  // as the tessera binary does (core/allocator.hpp)
    ThreadPool pool(0);
    const raster::TileGrid grid{1280, 720, 64};
    std::uint64_t kept = 0;
    for (auto _ : state) {
        raster::Rasterizer r({1280, 720}, 64, nv, pool);
        r.set_setup_isa(simd::available_isas().front());  // as a frame sets up: on this CPU's widest lanes
        r.draw(0, {clip, varyings, indices});
        const raster::Bins bins = raster::bin_triangles(r.triangles(), grid);
        kept = r.stats().binned;
        benchmark::DoNotOptimize(bins.references);
    }
    state.counters["kept"] = static_cast<double>(kept);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(indices.size() / 3));
}
BENCHMARK(BM_SetupAndBinning)->Arg(4)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Binning(benchmark::State& state) {
    const auto tris = raster::SetupList::of(random_triangles(static_cast<int>(state.range(0)), 0.05f), 2048);
    const raster::TileGrid grid{1280, 720, 64};
    for (auto _ : state) benchmark::DoNotOptimize(raster::bin_triangles(tris, grid));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Binning)->Arg(1000)->Arg(100000);

// As the rasterizer bins: counted, then filled, in parallel ranges on a pool of 2 workers.
void BM_BinningRanges(benchmark::State& state) {
    const auto tris = raster::SetupList::of(random_triangles(static_cast<int>(state.range(0)), 0.05f), 2048);
    const raster::TileGrid grid{1280, 720, 64};
    ThreadPool pool(2);
    const std::size_t ranges = raster::bin_ranges(tris, pool.thread_count());
    for (auto _ : state) benchmark::DoNotOptimize(raster::fill_bins(tris, grid, raster::count_bins(tris, grid, ranges, &pool), &pool));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BinningRanges)->Arg(100000)->UseRealTime();

void BM_TileRaster(benchmark::State& state) {
    const auto tris = raster::SetupList::of(random_triangles(2000, 0.2f));  // one block: references 0..1999
    std::vector<std::uint32_t> list(tris.size());
    for (std::uint32_t i = 0; i < list.size(); ++i) list[i] = i;
    ImageR32F depth(1280, 720, 1.0f);
    const raster::TileRect rect{576, 296, 640, 360};  // one 64x64 tile near the centre
    std::uint64_t fragments = 0;
    for (auto _ : state) {
        for (int y = rect.y0; y < rect.y1; ++y)
            for (int x = rect.x0; x < rect.x1; ++x) depth.at(x, y) = 1.0f;
        raster::rasterize_tile(rect, list, tris, raster::DepthFunc::Less, depth, [&](const raster::Fragment&) { ++fragments; });
    }
    benchmark::DoNotOptimize(fragments);
    state.counters["fragments/iter"] = static_cast<double>(fragments) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TileRaster)->Unit(benchmark::kMicrosecond);

// The SSAO shader (shaders_cpp/ssao.cpp) on one 64 x 16 block of the Cornell box at
// 256 x 256 per iteration, radius 0.1 (items = pixels). The second argument picks the
// instantiation: 0 = the scalar one (one pixel at a time), 1.. = the lane types of the
// instruction sets this CPU has, widest first.
void BM_SsaoShader(benchmark::State& state) {
    const Scene scene = make_cornell_box();
    RenderSettings s = settings(0);
    s.width = 256;
    s.height = 256;
    s.outputs = {"position", "normal"};
    const FrameResult f = render_frame(scene, s);
    const auto kernel = shaders::make_ssao_kernel(static_cast<int>(state.range(0)), shaders::KernelShape::Biased, 1);
    const auto noise = shaders::make_ssao_noise(static_cast<int>(state.range(0)), 1);
    shaders::SsaoUniforms u;
    u.kernel = &kernel;
    u.noise = &noise;
    u.projection = resolve_camera(scene, s).projection;
    u.radius = 0.1f;  // as the frame benchmarks
    u.bias = 0.0025f;
    const ImageR32F depth = shaders::view_depth_of(*f.buffers.position);
    const shaders::SsaoInputs in{*f.buffers.position, *f.buffers.normal, depth};
    ImageR32F out(s.width, s.height);
    const auto isas = simd::available_isas();
    std::optional<simd::Isa> isa;
    if (state.range(1) > 0) {
        if (state.range(1) > static_cast<std::int64_t>(isas.size())) {
            state.SkipWithError("no such instruction set on this CPU");
            return;
        }
        isa = isas[static_cast<std::size_t>(state.range(1) - 1)];
    }
    const shaders::Block block{96, 160, 120, 136, 1};
    simd::with_lane_type(isa, [&]<class Float>() {
        for (auto _ : state) {
            shaders::ssao_block<Float>(block, in, u, out, nullptr);
            benchmark::ClobberMemory();
        }
    });
    state.SetItemsProcessed(state.iterations() * 64 * 16);
    state.SetLabel(simd::path_name(isa));
}
BENCHMARK(BM_SsaoShader)->ArgsProduct({{16, 64}, {0, 1, 2, 3}});

}  // namespace

namespace {

// Why the thread pool gives each worker a contiguous slice of the items: two threads writing
// the G-buffer's five 1280x720 targets (48 bytes per pixel) row by row, either interleaved
// (row y to thread y % 2, as a shared counter hands them out) or in contiguous halves. On the
// 2-core machine the interleaved rows ran no faster than one thread, the halves twice as fast.
// Arg 0: one thread; 1: two, interleaved; 2: two, halves.
void BM_TargetWrites(benchmark::State& state) {
    constexpr int kW = 1280, kH = 720;
    constexpr int kBytes[5] = {16, 12, 4, 12, 4};
    std::vector<std::vector<float>> targets;
    for (int b : kBytes) targets.emplace_back(static_cast<std::size_t>(kW) * kH * b / 4, 0.0f);
    auto write_row = [&](int y) {
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const std::size_t row = static_cast<std::size_t>(kW) * static_cast<std::size_t>(kBytes[k] / 4);
            std::fill_n(targets[k].data() + static_cast<std::size_t>(y) * row, row, static_cast<float>(y));
        }
    };
    const int mode = static_cast<int>(state.range(0));
    for (auto _ : state) {
        if (mode == 0) {
            for (int y = 0; y < kH; ++y) write_row(y);
        } else {
            auto half = [&](int t) {
                for (int i = 0; i < kH / 2; ++i) write_row(mode == 1 ? 2 * i + t : t * (kH / 2) + i);
            };
            std::thread other(half, 1);
            half(0);
            other.join();
        }
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(state.iterations() * kW * kH * 48);
}
BENCHMARK(BM_TargetWrites)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

