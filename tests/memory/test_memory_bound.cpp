// The memory estimate that render_frame checks against --memory-budget before it allocates
// anything (FrameReport::memory_estimate), against what the frame then really allocates: the
// peak of the heap bytes live during render_frame above those live before it, counted by
// this program's operator new (heap_counter.cpp). The estimate must bound that peak on every
// benchmark scene and every configuration that changes what is allocated, or the budget's
// refusal can turn into an out-of-memory kill. And it must not be a guess far above it.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "heap_counter.hpp"
#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"
#include "scene/scene_source.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/textured_plane.hpp"

namespace tessera {
namespace {

struct Case {
    std::string name;
    int width = 1280, height = 720;
    unsigned threads = 2;
    void (*tweak)(RenderSettings&) = nullptr;
};

// The frame's peak heap above what was live before it, with the frame's result still held.
std::int64_t measured_peak(const Scene& scene, const RenderSettings& s, ThreadPool& pool, FrameResult& out) {
    const std::int64_t before = test::heap_count().live;
    test::reset_heap_peak();
    out = render_frame(scene, s, pool);
    return test::heap_count().peak - before;
}

void expect_bounded(const Scene& scene, const Case& c) {
    SCOPED_TRACE(scene.source + ", " + c.name);
    RenderSettings s;
    s.width = c.width, s.height = c.height, s.threads = c.threads;
    if (c.tweak) c.tweak(s);
    ThreadPool pool(s.threads);  // the pool's threads exist before the frame, as in bench and view
    FrameResult f;
    const std::int64_t peak = measured_peak(scene, s, pool, f);
    const auto estimate = static_cast<std::int64_t>(f.report.memory_estimate);
    std::printf("%s, %s: peak %.1f MiB, estimate %.1f MiB\n", scene.source.c_str(), c.name.c_str(), peak / 1048576.0,
                estimate / 1048576.0);
    EXPECT_LE(peak, estimate) << "the frame allocated more than its estimate";
    // Counted, not guessed: the estimate is not more than 1.5x what is used (a bound that
    // is too loose refuses frames that fit).
    EXPECT_LE(estimate, peak + peak / 2) << "the estimate is far above what the frame allocates";
}

const std::vector<Case>& cases() {
    static const std::vector<Case> c = {
        {"1280x720, defaults"},
        {"1280x720, 1 thread", 1280, 720, 1},
        {"1280x720, scalar shaders, no threads", 1280, 720, 0},
        {"1920x1080", 1920, 1080},
        {"half-resolution ray march", 1280, 720, 2, [](RenderSettings& s) {
             s.ssao.method = AoMethod::RayMarch;
             s.ssao.half_resolution = true;
         }},
        {"GTAO, bilateral blur", 1280, 720, 2, [](RenderSettings& s) {
             s.ssao.method = AoMethod::Gtao;
             s.blur = BlurMode::Bilateral;
         }},
        {"64 samples, tiles of 16", 1280, 720, 2, [](RenderSettings& s) {
             s.ssao.samples = 64;
             s.tile = 16;
         }},
        {"no SSAO", 1280, 720, 2, [](RenderSettings& s) { s.ssao.enabled = false; }},
    };
    return c;
}

TEST(MemoryEstimate, BoundsTheCornellBox) {
    const Scene scene = make_cornell_box();
    for (const Case& c : cases()) expect_bounded(scene, c);
}

TEST(MemoryEstimate, BoundsTheTexturedPlane) {
    const Scene scene = make_textured_plane();
    for (const Case& c : cases()) expect_bounded(scene, c);
}

// The large-scene benchmark at full size: 1 M triangles, where the front end's memory is most
// of the frame's.
TEST(MemoryEstimate, BoundsTheMillionTriangleSphereGrid) {
    const Scene scene = make_sphere_grid();
    for (const Case& c : {cases()[0], cases()[1]}) expect_bounded(scene, c);
}

// The scene's own vertex data: every mesh's vertex arrays and indices, once each (an instanced
// mesh is stored once, however often it is drawn).
std::uint64_t vertex_bytes(const Scene& scene) {
    std::uint64_t bytes = 0;
    for (const Mesh& m : scene.meshes)
        bytes += m.positions.size() * sizeof(m.positions[0]) + m.normals.size() * sizeof(m.normals[0]) +
                 m.uv0.size() * sizeof(m.uv0[0]) + m.colors0.size() * sizeof(m.colors0[0]) +
                 m.tangents.size() * sizeof(m.tangents[0]) + m.indices.size() * sizeof(m.indices[0]);
    return bytes;
}

std::uint64_t buffer_bytes(const FrameReport& report) {
    for (const auto& [what, bytes] : report.memory_parts)
        if (what.find("buffers") != std::string::npos) return bytes;
    return 0;
}

// Issue 16's bound: the 1 M-triangle frame's peak within twice its buffers plus the scene's
// vertex data. What the front end keeps beyond them (shaded vertices, set-up triangles, bins)
// must stay below their size: the set-up triangles are kept only as far as they survive
// culling, in the blocks they were made in (raster/setup_list.hpp), never copied together.
TEST(MemoryEstimate, MillionTrianglePeakIsWithinTwiceTheBuffersAndVertexData) {
    const Scene scene = make_sphere_grid();
    for (const unsigned threads : {1u, 2u}) {
        RenderSettings s;
        s.threads = threads;
        ThreadPool pool(threads);
        FrameResult f;
        const std::int64_t peak = measured_peak(scene, s, pool, f);
        const std::uint64_t buffers = buffer_bytes(f.report), vertices = vertex_bytes(scene);
        ASSERT_GT(buffers, 0u) << "the buffers' reservation is listed";
        std::printf("spheres_grid, %u threads: peak %.1f MiB; buffers %.1f MiB, vertex data %.1f MiB\n", threads, peak / 1048576.0,
                    buffers / 1048576.0, vertices / 1048576.0);
        EXPECT_LE(static_cast<std::uint64_t>(peak), 2 * (buffers + vertices));
    }
}

// The large benchmark scenes of scripts/make-bench-scenes.py (made by the memory.make_bench_scenes
// test): 15 625 instanced draws of 5 M triangles, and the textured city.
TEST(MemoryEstimate, BoundsTheGeneratedBenchmarkScenes) {
    for (const char* file : {"instances_5m.gltf", "city.gltf"}) {
        const Scene scene = load_scene(std::string(TESSERA_BENCH_SCENES_DIR) + "/" + file);
        expect_bounded(scene, cases()[0]);
    }
}

// The test scenes (instancing, blending, textures, an orthographic camera).
TEST(MemoryEstimate, BoundsTheTestScenes) {
    for (const char* file : {"blocks.gltf", "crevices.gltf", "textured_ortho.gltf", "thin.gltf"}) {
        const Scene scene = load_scene(std::string(TESSERA_TEST_SCENES_DIR) + "/" + file);
        expect_bounded(scene, cases()[0]);
    }
}

// A budget the buffers and shaded vertices fit but the set-up triangles do not: the frame is
// refused where the set-up triangles would be allocated, by a worker thread, with the error
// naming them, and the heap never held more than the budget (the refusal comes before the
// allocation, not after an out-of-memory kill).
TEST(MemoryEstimate, RefusesBeforeAllocatingPastTheBudget) {
    const Scene scene = make_sphere_grid(6);  // 216 spheres, 429 k triangles
    RenderSettings s;
    s.width = 640, s.height = 360, s.threads = 2;
    ThreadPool pool(s.threads);
    FrameResult fits;
    const std::int64_t peak = measured_peak(scene, s, pool, fits);
    std::uint64_t buffers = 0, vertices = 0, triangles = 0;
    for (const auto& [what, bytes] : fits.report.memory_parts) {
        if (what.find("buffers") != std::string::npos) buffers = bytes;
        if (what.find("shaded vertices") != std::string::npos) vertices = bytes;
        if (what.find("set-up triangles") != std::string::npos) triangles = bytes;
    }
    ASSERT_GT(buffers, 0u) << "the buffers' reservation is listed";
    ASSERT_GT(vertices, 0u) << "the shaded vertices' reservation is listed";
    ASSERT_GT(triangles, 0u) << "the set-up triangles' reservation is listed";
    s.memory_budget = buffers + vertices + 2 * 1048576 + triangles / 4;  // with a quarter of the set-up triangles
    ASSERT_LT(s.memory_budget, static_cast<std::uint64_t>(peak));
    fits = FrameResult{};
    const std::int64_t before = test::heap_count().live;
    test::reset_heap_peak();
    try {
        FrameResult refused = render_frame(scene, s, pool);
        ADD_FAILURE() << "a frame over its budget was rendered";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("more than the memory budget"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("set-up triangles"), std::string::npos) << e.what();
    }
    EXPECT_LE(test::heap_count().peak - before, static_cast<std::int64_t>(s.memory_budget));
}

}  // namespace
}  // namespace tessera
