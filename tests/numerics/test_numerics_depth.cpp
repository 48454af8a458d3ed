// Extreme cases of depth and position precision: near/far ratios with standard and reversed
// depth (7), geometry far from the origin (8), a million tiny triangles in one tile (16).
#include <atomic>

#include <glm/gtc/matrix_transform.hpp>

#include "numerics_helpers.hpp"
#include "raster/rasterizer.hpp"

namespace tessera::numerics {
namespace {

// The window depth the engine stores for view distance d: the projection in float (as the
// vertex shader computes it), the divide and the viewport mapping in double, then float.
float stored_depth(const glm::mat4& proj, double d, bool reversed) {
    const glm::vec4 c = proj * glm::vec4(0.0f, 0.0f, static_cast<float>(-d), 1.0f);
    const double z = static_cast<double>(c.z) / c.w;
    return static_cast<float>(reversed ? z : z * 0.5 + 0.5);
}

// Smallest relative change of distance at d that changes the stored depth.
double resolution(const glm::mat4& proj, double d, bool reversed) {
    const float at = stored_depth(proj, d, reversed);
    double lo = 0, hi = 1;
    if (stored_depth(proj, d * 2, reversed) == at) return INFINITY;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (stored_depth(proj, d * (1 + mid), reversed) == at ? lo : hi) = mid;
    }
    return hi;
}

TEST(Extreme, C07_DepthResolutionStandardAndReversed) {
    for (int e = 1; e <= 10; ++e) {
        Camera cam;
        cam.znear = 0.01f;
        cam.zfar = static_cast<float>(0.01 * std::pow(10.0, e));
        const glm::mat4 std_p = cam.projection(1.0f, false), rev_p = cam.projection(1.0f, true);
        const double mid = std::sqrt(static_cast<double>(cam.znear) * cam.zfar), far_d = 0.5 * cam.zfar;
        const double s_mid = resolution(std_p, mid, false), r_mid = resolution(rev_p, mid, true);
        const double s_far = resolution(std_p, far_d, false), r_far = resolution(rev_p, far_d, true);
        figure("c07_ratio_1e" + std::to_string(e), "standard " + num(s_mid) + " / " + num(s_far) + ", reversed " +
                                                       num(r_mid) + " / " + num(r_far) + " (relative resolution at the geometric middle / at far/2)");
        // Reversed-Z float depth resolves better than 1e-6 relative at every distance up to
        // ratio 1e10 (float's 24-bit mantissa, spread evenly in log distance).
        EXPECT_LT(r_mid, 1e-6);
        EXPECT_LT(r_far, 1e-6);
        if (e >= 4) {
            EXPECT_GT(s_far, 10 * r_far) << "standard depth loses precision far away";
        }
    }
}

// Two parallel planes 1e-4 apart (relative) at half the far distance, ratio 1e6: the nearer
// must win at every pixel. Standard depth z-fights; reversed does not.
int pixels_where_the_far_plane_wins(DepthMode mode) {
    Scene s = view_space_scene();
    s.cameras[0].znear = 0.01f;
    s.cameras[0].zfar = 1e4f;
    const float d = 5e3f, gap = d * 1e-4f;
    add_mesh(s, {{-1e4f, -1e4f, -d - gap}, {1e4f, -1e4f, -d - gap}, {0, 1e4f, -d - gap}}, {}, {}, -1);  // far plane first
    add_mesh(s, {{-1e4f, -1e4f, -d}, {1e4f, -1e4f, -d}, {0, 1e4f, -d}});
    RenderSettings r = settings(64, 64);
    r.depth = mode;
    r.outputs = {"position"};
    const FrameResult f = render_frame(s, r);
    int wrong = 0;
    for (const auto& p : f.buffers.position->texels()) wrong += std::fabs(p.z + d) > gap * 0.5f;
    return wrong;
}

TEST(Extreme, C07_ZFightingAtRatio1e6) {
    const int standard = pixels_where_the_far_plane_wins(DepthMode::Standard);
    const int reversed = pixels_where_the_far_plane_wins(DepthMode::Reversed);
    EXPECT_GT(standard, 0);
    EXPECT_EQ(reversed, 0);
    figure("c07_zfight_pixels_of_4096", "standard " + std::to_string(standard) + ", reversed " + std::to_string(reversed));
}

// 8. A 60 cm triangle 10^5 m from the origin, seen from 1 m by a rotated camera. The offsets
// are ordinary decimal numbers (not float-exact: float spaces 10^5 by 7.8 mm), as a glTF
// file's JSON doubles are. Each covered pixel's view-space position is compared with the
// exact (double) intersection of its ray with the triangle's plane, with the camera-relative
// (double) model-view and without; and the coverage with that of the same scene at the origin.
struct FarRun {
    double worst_error = 0;          // metres, view space
    int covered = 0;
    std::vector<char> coverage;      // per pixel
};

FarRun far_from_origin(const glm::dvec3& origin, bool camera_relative) {
    Scene s;
    s.source = "far";
    const glm::dmat4 rot = glm::rotate(glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(0, 1, 0)), 0.2, glm::dvec3(1, 0, 0));
    const glm::dmat4 object = glm::translate(glm::dmat4(1.0), origin) * rot;
    Camera cam;
    cam.znear = 0.05f;
    cam.zfar = 10.0f;
    cam.world = object * glm::translate(glm::dmat4(1.0), glm::dvec3(0.0123456789, 0.0234567891, 1.0345678912));
    s.cameras.push_back(cam);
    const std::vector<glm::vec3> tri{{-0.3f, -0.3f, 0}, {0.3f, -0.3f, 0}, {0, 0.3f, 0}};
    add_mesh(s, tri, {}, {}, -1, object);
    RenderSettings r = settings(64, 64);
    r.camera_relative = camera_relative;
    r.outputs = {"position"};
    const FrameResult f = render_frame(s, r);
    // The exact view-space plane of the triangle, from the scene's double matrices.
    const glm::dmat4 mv = glm::inverse(cam.world) * object;
    glm::dvec3 v[3];
    for (int i = 0; i < 3; ++i) v[i] = glm::dvec3(mv * glm::dvec4(glm::dvec3(tri[static_cast<std::size_t>(i)]), 1.0));
    const glm::dvec3 n = glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
    FarRun run;
    for (const auto& p : f.buffers.position->texels()) {
        run.coverage.push_back(p.w != 0.0f);
        if (p.w == 0.0f) continue;
        const glm::dvec3 q(p);
        const glm::dvec3 dir = glm::normalize(q);
        const glm::dvec3 exact = dir * (glm::dot(n, v[0]) / glm::dot(n, dir));
        run.worst_error = std::max(run.worst_error, glm::length(exact - q));
        ++run.covered;
    }
    return run;
}

int coverage_changes(const FarRun& a, const FarRun& b) {
    int changed = 0;
    for (std::size_t i = 0; i < a.coverage.size(); ++i) changed += a.coverage[i] != b.coverage[i];
    return changed;
}

TEST(Extreme, C08_GeometryFarFromTheOrigin) {
    const glm::dvec3 far(100000.123456789, 20000.987654321, -30000.314159265);
    const FarRun at_origin = far_from_origin(glm::dvec3(0.0), true);
    const FarRun with = far_from_origin(far, true), without = far_from_origin(far, false);
    ASSERT_GT(at_origin.covered, 100);
    EXPECT_LT(with.worst_error, 1e-6);
    EXPECT_EQ(coverage_changes(with, at_origin), 0) << "the same pixels are covered 1e5 m from the origin";
    EXPECT_GT(without.worst_error, 1e-4);
    figure("c08_far_from_origin_view_z_error_m", "camera-relative " + num(with.worst_error) + ", float model-view " +
                                                     num(without.worst_error));
    figure("c08_far_from_origin_coverage_changed_of_4096",
           "camera-relative " + std::to_string(coverage_changes(with, at_origin)) + ", float model-view " +
               std::to_string(coverage_changes(without, at_origin)));
}

// 16. A million tiny triangles inside one 64x64 tile: those that contain no pixel centre are
// dropped at setup (their pixel bounding box is empty), those that do are binned exactly once,
// and the rasterizer's memory is what the figure states: proportional to the binned count.
struct TinyTriangleRun {
    raster::RasterStats stats;
    long fragments = 0;
};

TinyTriangleRun million_tiny_triangles(bool around_pixel_centres) {
    const int n = 1000000;
    std::vector<glm::vec4> clip;
    std::vector<std::uint32_t> idx;
    clip.reserve(3 * n);
    idx.reserve(3 * n);
    for (int i = 0; i < n; ++i) {
        // Either a 0.05-pixel triangle around the centre of pixel i mod 4096 of the tile, or
        // one on a 0.06-pixel lattice that mostly falls between centres.
        const float x = around_pixel_centres ? static_cast<float>(i % 64) + 0.48f : static_cast<float>(i % 1000) * 0.06f + 1.0f;
        const float y = around_pixel_centres ? static_cast<float>((i / 64) % 64) + 0.48f : static_cast<float>(i / 1000) * 0.06f + 1.0f;
        for (auto [dx, dy] : {std::pair{0.0f, 0.0f}, std::pair{0.05f, 0.0f}, std::pair{0.0f, 0.05f}}) {
            clip.emplace_back((x + dx) / 128.0f * 2 - 1, 1 - (y + dy) / 128.0f * 2, 0.5f, 1.0f);
            idx.push_back(static_cast<std::uint32_t>(idx.size()));
        }
    }
    ThreadPool pool(2);
    raster::Rasterizer r({128, 128}, 64, 0, pool);
    const std::vector<float> none;
    r.draw(0, {clip, none, idx, raster::CullMode::None});
    ImageR32F depth(128, 128, 1.0f);
    r.set_depth_func(raster::DepthFunc::Always);
    std::atomic<long> fragments{0};
    r.execute(depth, [&](const raster::Fragment&) { fragments.fetch_add(1, std::memory_order_relaxed); });
    return {r.stats(), fragments.load()};
}

TEST(Extreme, C16_MillionTinyTrianglesInOneTile) {
    std::string text;
    for (bool centred : {false, true}) {
        const TinyTriangleRun run = million_tiny_triangles(centred);
        const auto& st = run.stats;
        EXPECT_EQ(st.submitted, 1000000u);
        EXPECT_EQ(st.bin_references, st.binned) << "each tiny triangle lands in exactly one tile";
        EXPECT_LE(static_cast<std::uint64_t>(run.fragments), st.binned) << "a tiny triangle covers at most one centre";
        if (centred) {
            EXPECT_EQ(st.binned, 1000000u);
            EXPECT_EQ(run.fragments, 1000000);
        }
        const double mib = static_cast<double>(st.binned) * (sizeof(raster::SetupTriangle) + sizeof(std::uint32_t)) / 1048576.0;
        text += std::string(centred ? "around pixel centres: " : "on a 0.06-pixel lattice: ") + std::to_string(st.binned) +
                " binned, " + std::to_string(run.fragments) + " fragments, " + num(mib) + " MiB; ";
    }
    figure("c16_million_triangles_in_one_tile", text + "(" + std::to_string(sizeof(raster::SetupTriangle)) +
                                                    "-byte set-up triangle + 4-byte bin entry per binned triangle)");
}

}  // namespace
}  // namespace tessera::numerics
