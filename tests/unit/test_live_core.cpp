// The live viewer's window-free parts: its render thread gives the frames render_frame gives,
// the newest request wins, refusals come back as messages; the camera rig starts where the
// file's camera is and moves as the mouse says.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "live/camera_rig.hpp"
#include "live/render_worker.hpp"
#include "scene/cornell.hpp"

namespace tessera::live {
namespace {

RenderSettings small() {
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.threads = 2;
    return s;
}

// A request for the file's first camera at small().
LiveRequest request(std::uint64_t serial) {
    LiveRequest r;
    r.serial = serial;
    r.settings = small();
    r.settings.camera = 0;
    return r;
}

std::shared_ptr<const LiveFrame> wait_for(RenderWorker& w, std::uint64_t serial) {
    for (int i = 0; i < 3000; ++i) {
        if (auto f = w.take(); f && f->serial == serial) return f;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return nullptr;
}

bool same_final(const FrameResult& a, const FrameResult& b) {
    const ImageRGBA8 &x = *a.buffers.final, &y = *b.buffers.final;
    if (x.width() != y.width() || x.height() != y.height()) return false;
    for (int j = 0; j < x.height(); ++j)
        for (int i = 0; i < x.width(); ++i)
            if (x.at(i, j) != y.at(i, j)) return false;
    return true;
}

TEST(RenderWorker, GivesTheFrameRenderFrameGives) {
    RenderWorker w(make_cornell_box());
    w.submit(request(1));
    const auto f = wait_for(w, 1);
    ASSERT_TRUE(f);
    ASSERT_TRUE(f->error.empty()) << f->error;
    EXPECT_TRUE(same_final(f->frame, render_frame(make_cornell_box(), small())));
}

TEST(RenderWorker, ASceneWithoutCamerasIsSeenThroughTheDefaultCamera) {
    Scene scene = make_cornell_box();
    scene.cameras.clear();
    RenderWorker w(scene);
    LiveRequest r = request(7);
    r.settings.camera = -1;  // as tessera render without --camera
    w.submit(r);
    const auto f = wait_for(w, 7);
    ASSERT_TRUE(f && f->error.empty());
    EXPECT_EQ(f->frame.report.camera, "default");
    EXPECT_TRUE(same_final(f->frame, render_frame(scene, small())));
}

TEST(RenderWorker, TheNewestRequestWins) {
    RenderWorker w(make_cornell_box());
    for (std::uint64_t i = 1; i <= 5; ++i) {
        LiveRequest r = request(i);
        r.settings.ssao.samples = static_cast<int>(4 * i);
        w.submit(r);
    }
    const auto f = wait_for(w, 5);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->settings.ssao.samples, 20);
    EXPECT_FALSE(w.busy());
    EXPECT_EQ(w.take(), nullptr);  // nothing newer is left over
}

TEST(RenderWorker, ARefusedFrameComesBackAsAMessage) {
    RenderWorker w(make_cornell_box());
    LiveRequest r = request(3);
    r.settings.memory_budget = 1024;  // bytes: no frame fits
    w.submit(r);
    const auto f = wait_for(w, 3);
    ASSERT_TRUE(f);
    EXPECT_NE(f->error.find("memory budget"), std::string::npos) << f->error;
    EXPECT_FALSE(f->frame.buffers.final.has_value());
}

TEST(RenderWorker, TracesThePickedPixelOfTheSameFrame) {
    RenderWorker w(make_cornell_box());
    LiveRequest r = request(2);
    r.trace = glm::ivec2(30, 20);
    w.submit(r);
    const auto f = wait_for(w, 2);
    ASSERT_TRUE(f && f->trace);
    EXPECT_EQ(f->trace->x, 30);
    EXPECT_EQ(f->trace->final, f->frame.buffers.final->at(30, 20));
    EXPECT_TRUE(f->trace->mismatches.empty());
}

double max_difference(const glm::dmat4& a, const glm::dmat4& b) {
    double d = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

TEST(CameraRig, StartsWhereTheFilesCameraIsAndKeepsItsLens) {
    const Scene scene = make_cornell_box();
    const Camera& c = scene.cameras.front();
    const CameraRig rig(c, scene.world_bounds());
    const Camera got = rig.camera();
    EXPECT_LT(max_difference(got.world, c.world), 1e-9);
    EXPECT_EQ(got.yfov, c.yfov);
    EXPECT_EQ(got.znear, c.znear);
}

TEST(CameraRig, AFullTurnComesBackAndDollyApproachesTheTarget) {
    const Scene scene = make_cornell_box();
    const Camera& c = scene.cameras.front();
    CameraRig rig(c, scene.world_bounds());
    const double pixels_per_turn = 2.0 * 3.14159265358979323846 / 0.005;
    rig.orbit(pixels_per_turn / 2.0, 0.0);
    const glm::dvec3 half(rig.camera().world[3]);
    EXPECT_GT(glm::length(half - glm::dvec3(c.world[3])), 0.5);  // the other side of the box
    rig.orbit(pixels_per_turn / 2.0, 0.0);
    EXPECT_LT(max_difference(rig.camera().world, c.world), 1e-9);
    const glm::dvec3 centre = glm::dvec3(scene.world_bounds().min + scene.world_bounds().max) * 0.5;
    const double before = glm::length(glm::dvec3(rig.camera().world[3]) - centre);
    rig.dolly(3.0);
    EXPECT_LT(glm::length(glm::dvec3(rig.camera().world[3]) - centre), before);
}

TEST(CameraRig, PitchStopsShortOfTheVertical) {
    const Scene scene = make_cornell_box();
    CameraRig rig(scene.cameras.front(), scene.world_bounds());
    rig.orbit(0.0, -1e6);  // far past straight up
    const glm::dmat4 w = rig.camera().world;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(w[c][r]));
    EXPECT_GT(std::abs(glm::normalize(glm::dvec3(w[2])).y), 0.99);  // looking (nearly) straight down or up
}

}  // namespace
}  // namespace tessera::live
