// Google Benchmark micro-benchmarks of the pipeline's stages on the Cornell box. They measure;
// they assert nothing. Run: build/release/tests/tessera_benchmarks [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include "pipeline/renderer.hpp"
#include "raster/binner.hpp"
#include "raster/setup.hpp"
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
        benchmark::DoNotOptimize(raster::setup_triangle(a, b, c, {1280, 720}, raster::CullMode::Back, t, order));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_TriangleSetup);

void BM_SsaoFragment(benchmark::State& state) {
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
    const shaders::SsaoInputs in{*f.buffers.position, *f.buffers.normal};
    int x = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(shaders::ssao_fragment(64 + (x & 127), 128, in, u));
        ++x;
    }
}
BENCHMARK(BM_SsaoFragment)->Arg(16)->Arg(64);

}  // namespace

BENCHMARK_MAIN();
