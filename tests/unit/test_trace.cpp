// tessera trace: the fragment history names every fragment and why it lost, and the traced
// SSAO samples add up to the AO the shader wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "debug/pixel_trace.hpp"
#include "pipeline/frame_check_rules.hpp"
#include "pipeline/frame_checks.hpp"
#include "pipeline/renderer.hpp"
#include "scene/analytic_scenes.hpp"
#include "scene/cornell.hpp"

namespace tessera {
namespace {

RenderSettings small() {
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.threads = 2;
    return s;
}

TEST(Trace, EverySsaoSampleIsListedAndAddsUpToTheShadersAo) {
    const Scene scene = make_cornell_box();
    for (auto [x, y] : {std::pair{20, 40}, std::pair{32, 24}, std::pair{50, 45}, std::pair{1, 1}}) {
        const debug::PixelTrace t = debug::trace_pixel(scene, small(), x, y);
        if (!t.covered) continue;
        EXPECT_EQ(t.samples.size(), 16u) << x << "," << y;
        EXPECT_NEAR(t.ao_traced, t.ao_shader, 1e-6f) << x << "," << y;
        EXPECT_TRUE(t.mismatches.empty()) << x << "," << y << ": " << (t.mismatches.empty() ? "" : t.mismatches[0]);
        EXPECT_EQ(t.taps.size(), 16u);
        int passed = 0;
        for (const auto& f : t.fragments) passed += f.outcome == "passed";
        EXPECT_EQ(passed, 1) << "exactly one fragment wrote pixel " << x << "," << y;
    }
}

TEST(Trace, NamesDepthLossesAndBackFaces) {
    // Two quads facing the camera, one behind the other, and a back-facing one.
    Scene s;
    s.source = "layers";
    test::add_quad(s, {-1, -1, -1}, {2, 0, 0}, {0, 2, 0});      // front, z = -1
    test::add_quad(s, {-1, -1, -2}, {2, 0, 0}, {0, 2, 0});      // behind it
    test::add_quad(s, {-1, -1, -0.5f}, {0, 2, 0}, {2, 0, 0});   // facing away
    s.cameras.push_back(test::look_at({0, 0, 1}, {0, 0, -1}));
    const debug::PixelTrace t = debug::trace_pixel(s, small(), 32, 24);
    ASSERT_EQ(t.fragments.size(), 3u);
    EXPECT_EQ(t.fragments[0].outcome, "passed");
    EXPECT_EQ(t.fragments[1].outcome, "depth");
    EXPECT_EQ(t.fragments[2].outcome, "culled");
}

TEST(Trace, NamesTheFillRuleTie) {
    // Two triangles sharing the diagonal of a quad; with an orthographic camera the diagonal
    // runs through pixel centres of a square image.
    Scene s;
    s.source = "diagonal";
    test::add_quad(s, {-1, -1, -1}, {2, 0, 0}, {0, 2, 0});
    Camera c;
    c.type = Camera::Type::Orthographic;
    c.xmag = c.ymag = 1.0f;
    c.znear = 0.1f;
    c.zfar = 10.0f;
    s.cameras.push_back(c);
    RenderSettings r = small();
    r.width = r.height = 64;
    int ties = 0;
    for (int i = 0; i < 64; ++i) {
        const debug::PixelTrace t = debug::trace_pixel(s, r, i, 63 - i);
        for (const auto& f : t.fragments) ties += f.outcome == "fill-rule tie";
        int passed = 0;
        for (const auto& f : t.fragments) passed += f.outcome == "passed";
        EXPECT_EQ(passed, 1) << "pixel " << i << "," << 63 - i;
    }
    EXPECT_GT(ties, 0) << "no pixel centre fell exactly on the shared diagonal";
}

TEST(FrameChecks, AFailedCheckSaysHowToReproduceThatPixel) {
    const Scene scene = make_cornell_box();
    RenderSettings s = small();
    s.ssao.samples = 8;
    FrameResult f = render_frame(scene, s);
    EXPECT_FALSE(check_frame(f.buffers, scene, s).has_value()) << "a correct frame fails its checks";
    f.buffers.ssao->at(3, 4) = NAN;
    const auto failure = check_frame(f.buffers, scene, s);
    ASSERT_TRUE(failure.has_value());
    EXPECT_EQ(failure->buffer, "ssao");
    EXPECT_EQ(failure->x, 3);
    EXPECT_EQ(failure->y, 4);
    EXPECT_NE(failure->message.find("tessera trace cornell --width 64 --height 48 --ssao-samples 8 --pixel 3,4"), std::string::npos)
        << failure->message;
    EXPECT_NE(failure->message.find("--break-pixel 3,4:ssao"), std::string::npos) << failure->message;
    f.buffers.ssao->at(3, 4) = 0.5f;
    f.buffers.normal->at(10, 20) = glm::vec3(0.0f, 2.0f, 0.0f);
    const auto normal = check_frame(f.buffers, scene, s);
    ASSERT_TRUE(normal.has_value());
    EXPECT_EQ(normal->buffer, "normal");
    EXPECT_NE(normal->message.find(":gbuffer"), std::string::npos);
}

// Scanned in parallel, the check still names the first bad pixel in row-major order.
TEST(FrameChecks, AParallelScanFindsTheSameFirstPixel) {
    const Scene scene = make_cornell_box();
    RenderSettings s = small();
    s.height = 100;  // several bands of rows
    FrameResult f = render_frame(scene, s);
    f.buffers.lighting->at(50, 90) = glm::vec3(NAN);
    f.buffers.lighting->at(5, 70) = glm::vec3(INFINITY);
    f.buffers.lighting->at(60, 33) = glm::vec3(NAN);
    f.buffers.lighting->at(2, 33) = glm::vec3(0.0f, -INFINITY, 0.0f);
    ThreadPool pool(3);
    for (ThreadPool* p : {static_cast<ThreadPool*>(nullptr), &pool}) {
        const auto failure = check_frame(f.buffers, scene, s, p);
        ASSERT_TRUE(failure.has_value());
        EXPECT_EQ(failure->buffer, "lighting");
        EXPECT_EQ(failure->x, 2);
        EXPECT_EQ(failure->y, 33);
    }
}

// The passes check blocks of the buffers as they go (FrameCheck). Whatever blocks a buffer is
// cut into, in whatever order and on whatever threads they are scanned, the check names the
// same first bad texel as the scan of the finished frame, in the body of a row's vectors or in
// its last texels alike.
// The row test runs on 4, 8 and 16 lanes (this CPU's widest, inside the passes): on every
// instruction set this CPU has, it finds one bad texel wherever it lies, in a vector or in the
// tail, and passes a row of good ones, for each rule.
TEST(FrameChecks, TheRowTestFindsABadTexelAtEveryLaneWidth) {
    using check::RuleId;
    const auto row_bad = [](simd::Isa isa, RuleId rule, int channels, const std::vector<float>& row, int n) {
        return check::any_bad_row_on(isa, rule, channels, row.data(), n);
    };
    struct Case {
        RuleId rule;
        int channels;
        std::vector<float> good, bad;  // one texel each
    };
    const Case cases[] = {{RuleId::Finite, 4, {1.0f, -2.0f, 3.0f, 1.0f}, {1.0f, INFINITY, 3.0f, 1.0f}},
                          {RuleId::Finite, 3, {0.5f, 0.25f, 8.0f}, {0.5f, 0.25f, NAN}},
                          {RuleId::UnitInterval, 1, {0.75f}, {1.0001f}},
                          {RuleId::UnitInterval, 1, {0.0f}, {NAN}},
                          {RuleId::UnitNormal, 3, {0.0f, 0.6f, 0.8f}, {0.0f, 0.6f, 0.81f}},
                          {RuleId::UnitNormal, 3, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -INFINITY}}};
    for (const Case& c : cases)
        for (const simd::Isa lanes : simd::available_isas())
            for (const int n : {1, 3, 16, 37}) {
                std::vector<float> row;
                for (int x = 0; x < n; ++x) row.insert(row.end(), c.good.begin(), c.good.end());
                EXPECT_FALSE(row_bad(lanes, c.rule, c.channels, row, n)) << simd::isa_name(lanes) << ", " << n << " texels";
                for (int at = 0; at < n; ++at) {
                    std::vector<float> one = row;
                    std::copy(c.bad.begin(), c.bad.end(), one.begin() + at * c.channels);
                    EXPECT_TRUE(row_bad(lanes, c.rule, c.channels, one, n)) << simd::isa_name(lanes) << ", bad texel " << at << " of " << n;
                }
            }
}

TEST(FrameChecks, BlocksScannedInAnyOrderFindTheSameFirstPixel) {
    const Scene scene = make_cornell_box();
    RenderSettings s = small();
    s.width = 70;  // rows of 70 texels: 17 vectors of 4, and 2 more
    s.height = 100;
    FrameResult f = render_frame(scene, s);
    ASSERT_FALSE(check_frame(f.buffers, scene, s).has_value());
    const auto by_blocks = [&](CheckedBuffer which, int bw, int bh, unsigned seed) {
        std::vector<shaders::Block> blocks;
        for (int y = 0; y < s.height; y += bh)
            for (int x = 0; x < s.width; x += bw) blocks.push_back({x, std::min(s.width, x + bw), y, std::min(s.height, y + bh), 1});
        std::mt19937 rng(seed);
        std::shuffle(blocks.begin(), blocks.end(), rng);
        FrameCheck check;
        ThreadPool pool(3);
        pool.parallel_for(blocks.size(), [&](std::size_t i) { check.scan(f.buffers, which, blocks[i]); });
        check.mark_scanned(which);
        return check.finish(f.buffers, scene, s, nullptr);
    };
    const auto expect_same = [&](CheckedBuffer which, const std::string& name, int x, int y) {
        const auto whole = check_frame(f.buffers, scene, s);
        ASSERT_TRUE(whole.has_value());
        EXPECT_EQ(whole->buffer, name);
        EXPECT_EQ(whole->x, x);
        EXPECT_EQ(whole->y, y);
        for (auto [bw, bh, seed] : {std::tuple{70, 100, 1u}, std::tuple{16, 8, 2u}, std::tuple{13, 7, 3u}, std::tuple{1, 1, 4u}}) {
            const auto blocks = by_blocks(which, bw, bh, seed);
            ASSERT_TRUE(blocks.has_value()) << bw << "x" << bh;
            EXPECT_EQ(blocks->buffer, whole->buffer);
            EXPECT_EQ(blocks->x, whole->x) << bw << "x" << bh;
            EXPECT_EQ(blocks->y, whole->y) << bw << "x" << bh;
            EXPECT_EQ(blocks->problem, whole->problem);
        }
    };
    // Normals: too long in a row's last texel, NaN later in the same row, too short earlier
    // in a later row; the first in row-major order is the tail texel.
    f.buffers.normal->at(69, 40) = glm::vec3(0.0f, 0.0f, 1.0015f);
    f.buffers.normal->at(3, 41) = glm::vec3(0.0f, 0.998f, 0.0f);
    f.buffers.normal->at(50, 60) = glm::vec3(NAN, 0.0f, 0.0f);
    expect_same(CheckedBuffer::Normal, "normal", 69, 40);
    f.buffers.normal->at(69, 40) = glm::vec3(0.0f, 0.0f, 1.0f);
    f.buffers.normal->at(3, 41) = glm::vec3(0.0f, 1.0f, 0.0f);
    f.buffers.normal->at(50, 60) = glm::vec3(0.0f, 0.0f, 0.0f);  // zero: nothing drawn, allowed
    // AO: NaN in a row's vectors, above 1 in an earlier row's tail.
    f.buffers.ssao_blur->at(8, 90) = NAN;
    f.buffers.ssao_blur->at(68, 12) = 1.0001f;
    expect_same(CheckedBuffer::SsaoBlur, "ssao_blur", 68, 12);
    f.buffers.ssao_blur->at(68, 12) = 1.0f;
    expect_same(CheckedBuffer::SsaoBlur, "ssao_blur", 8, 90);
    f.buffers.ssao_blur->at(8, 90) = 0.0f;
    // Position: infinity in w alone is caught too.
    f.buffers.position->at(20, 99) = glm::vec4(0.0f, 0.0f, -1.0f, INFINITY);
    expect_same(CheckedBuffer::Position, "position", 20, 99);
}

}  // namespace
}  // namespace tessera
