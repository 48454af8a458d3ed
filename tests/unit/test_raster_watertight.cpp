// Watertightness in the spirit of dEQP's FillRuleCase: meshes whose triangles share edges,
// drawn with every fragment counted (depth test off). Every pixel inside the mesh is hit
// exactly once, none twice, none missed — also in perspective, across the near plane and
// across the guard band. And clipping: coverage equals the reference of the clipped polygon.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "raster/clipper.hpp"
#include "raster/fixed_point.hpp"
#include "reference_raster.hpp"

namespace tessera {
namespace {

constexpr int kW = 96, kH = 64;

// Fragments per pixel for an indexed mesh in clip space, depth test off.
std::vector<int> hit_counts(const std::vector<glm::vec4>& clip, const std::vector<std::uint32_t>& idx, int tile = 16,
                            unsigned threads = 2) {
    ThreadPool pool(threads);
    raster::Rasterizer r({kW, kH}, tile, 0, pool);
    r.set_depth_func(raster::DepthFunc::Always);
    const std::vector<float> none;
    r.draw(0, {clip, none, idx, raster::CullMode::None});
    ImageR32F depth(kW, kH, 1.0f);
    std::vector<int> hits(kW * kH, 0);
    r.execute(depth, [&](const raster::Fragment& f) { ++hits[static_cast<std::size_t>(f.y) * kW + f.x]; });
    return hits;
}

// Checks every pixel: inside(x, y) returns the signed distance in pixels of the pixel centre
// from the mesh's boundary (> 0 inside). Within 0.01 px of the boundary either count is fine.
template <class Inside>
void expect_exactly_once_inside(const std::vector<int>& hits, Inside inside, int min_inside) {
    int n_inside = 0, doubles = 0, holes = 0, spill = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const int h = hits[static_cast<std::size_t>(y) * kW + x];
            const double d = inside(x + 0.5, y + 0.5);
            if (h > 1) ++doubles;
            if (d > 0.01) { ++n_inside; if (h != 1) ++holes; }
            if (d < -0.01 && h != 0) ++spill;
        }
    EXPECT_EQ(doubles, 0) << "pixels hit twice";
    EXPECT_EQ(holes, 0) << "pixels inside the mesh not hit";
    EXPECT_EQ(spill, 0) << "pixels outside the mesh hit";
    EXPECT_GE(n_inside, min_inside);
}

// Signed distance (pixels) of p from the convex polygon given in window coordinates (CCW or CW).
double convex_distance(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    double area = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        area += a.x * b.y - b.x * a.y;
    }
    const double sign = area > 0 ? 1 : -1;
    double d = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const glm::dvec2 e = b - a;
        d = std::min(d, sign * (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / std::sqrt(e.x * e.x + e.y * e.y));
    }
    return d;
}

glm::vec4 at_pixel(double x, double y, float w = 1.0f) {
    return {static_cast<float>((x / kW * 2 - 1) * w), static_cast<float>((1 - y / kH * 2) * w), 0.0f, w};
}

TEST(Watertight, FanAroundAPoint) {
    std::vector<glm::vec4> clip{at_pixel(40.3, 30.7)};
    std::vector<glm::dvec2> rim;
    const int n = 61;
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * i / n;
        rim.emplace_back(40.3 + 38.0 * std::cos(a), 30.7 + 27.0 * std::sin(a));
        clip.push_back(at_pixel(rim.back().x, rim.back().y));
    }
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = 0; i < n; ++i) idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % n});
    // The boundary vertices are snapped to 1/256 px: compare against the snapped rim.
    for (auto& p : rim) p = glm::dvec2(std::nearbyint(p.x * 256) / 256, std::nearbyint(p.y * 256) / 256);
    for (int tile : {8, 16, 64})
        expect_exactly_once_inside(hit_counts(clip, idx, tile), [&](double x, double y) { return convex_distance(rim, {x, y}); },
                                   2000);
}

// A jittered grid with a random diagonal per cell: a random triangulation of a rectangle
// that covers the viewport and more, so every pixel is inside.
TEST(Watertight, RandomTriangulationOfASquare) {
    Pcg32 rng(5);
    const int n = 17;
    std::vector<glm::vec4> clip;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            double x = -7.3 + (kW + 14.6) * i / n, y = -5.1 + (kH + 10.2) * j / n;
            if (i > 0 && i < n) x += (rng.next_float() - 0.5) * 0.8 * (kW + 14.6) / n;
            if (j > 0 && j < n) y += (rng.next_float() - 0.5) * 0.8 * (kH + 10.2) / n;
            clip.push_back(at_pixel(x, y));
        }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            if (rng.next_float() < 0.5) idx.insert(idx.end(), {a, b, d, a, d, c});
            else idx.insert(idx.end(), {a, b, c, b, d, c});
        }
    expect_exactly_once_inside(hit_counts(clip, idx), [](double, double) { return 1.0; }, kW * kH);
}

// A ground plane seen in perspective that extends behind the camera: the near plane clips
// it. A pixel is inside if its ray meets the plane within the grid, at least `near` away.
TEST(Watertight, PerspectiveGridClippedByTheNearPlane) {
    const float fov = 1.1f, aspect = static_cast<float>(kW) / kH, znear = 0.5f;
    const glm::mat4 proj = glm::perspective(fov, aspect, znear, 100.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0.2f, 1.0f, 0.0f), glm::vec3(0.3f, 0.2f, -3.0f), glm::vec3(0, 1, 0));
    const int n = 12;
    const float half = 6.0f;
    std::vector<glm::vec4> clip;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            clip.push_back(proj * view * glm::vec4(-half + 2 * half * i / n, 0.0f, -half + 2 * half * j / n, 1.0f));
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    const glm::dmat4 inv_view = glm::inverse(glm::dmat4(view));
    const double t = std::tan(fov / 2.0);
    auto inside = [&](double px, double py) {
        const glm::dvec3 dir_view((px / kW * 2 - 1) * t * aspect, (1 - py / kH * 2) * t, -1.0);
        const glm::dvec3 o = glm::dvec3(inv_view[3]);
        const glm::dvec3 d = glm::dvec3(inv_view * glm::dvec4(dir_view, 0.0));
        if (!(d.y < 0)) return -1.0;
        const double s = -o.y / d.y;  // view depth = s (dir_view.z = -1)
        const glm::dvec3 p = o + s * d;
        // Distance to the nearest boundary, in world units converted roughly to pixels.
        const double world_per_px = s * 2 * t / kH;
        const double m = std::min({half - std::fabs(p.x), half - std::fabs(p.z), s - znear});
        return m / world_per_px;
    };
    int clipped_triangles = 0;
    for (std::size_t k = 0; k < idx.size(); k += 3) {
        bool any_behind = false;
        for (int c = 0; c < 3; ++c) any_behind = any_behind || clip[idx[k + c]].z < -clip[idx[k + c]].w;
        clipped_triangles += any_behind;
    }
    ASSERT_GT(clipped_triangles, 5) << "the test must cross the near plane";
    expect_exactly_once_inside(hit_counts(clip, idx), inside, 1500);
}

// Vertices a million viewport widths away: the guard band clips them, and the viewport is
// covered exactly once, with no wrap-around and no overflow.
TEST(Watertight, GuardBandClippingOfAMeshFarOutside) {
    const double far = 1e6;
    std::vector<glm::vec4> clip{at_pixel(kW * 0.5 + 0.3, kH * 0.5 - 0.2)};
    const int n = 9;
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * (i + 0.25) / n;
        clip.push_back(at_pixel(kW * 0.5 + far * kW * std::cos(a), kH * 0.5 + far * kH * std::sin(a)));
    }
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = 0; i < n; ++i) idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % n});
    expect_exactly_once_inside(hit_counts(clip, idx), [](double, double) { return 1.0; }, kW * kH);
}

// Reference coverage of a clipped triangle: the engine's clipper (whose geometry is checked
// below), then the exact reference on each triangle of the fan.
std::vector<int> reference_of_clipped(glm::vec4 a, glm::vec4 b, glm::vec4 c) {
    const raster::ClipPlanes planes{static_cast<float>(2 * raster::kGuardBandHalfExtent / kW),
                                    static_cast<float>(2 * raster::kGuardBandHalfExtent / kH)};
    raster::ClipScratch s;
    for (const auto& v : {a, b, c}) s.in.push_back({v, 0});
    raster::clip_polygon(s, 0, planes);
    std::vector<int> hits(kW * kH, 0);
    for (std::size_t k = 1; k + 1 < s.in.size(); ++k) {
        const glm::vec4 v[3] = {s.in[0].clip, s.in[k].clip, s.in[k + 1].clip};
        for (auto p : test::reference_coverage(test::snap_triangle(v, kW, kH), kW, kH)) ++hits[p];
    }
    return hits;
}

TEST(Clipping, CoverageEqualsTheReferenceOfTheClippedPolygon) {
    Pcg32 rng(17);
    auto u = [&] { return rng.next_float() * 2.0f - 1.0f; };
    int crossing_near = 0, crossing_w0 = 0;
    for (int i = 0; i < 400; ++i) {
        glm::vec4 v[3];
        for (auto& p : v) {
            const float w = u() * 3.0f;  // w in [-3, 3]: some behind the camera
            p = glm::vec4(u() * 4.0f, u() * 4.0f, u() * 2.0f, w);
            if (i % 4 == 0) p.x *= 1e6f;  // far outside the guard band
        }
        bool neg_w = false, behind = false;
        for (const auto& p : v) {
            neg_w = neg_w || p.w < 0;
            behind = behind || p.z < -p.w;
        }
        crossing_w0 += neg_w;
        crossing_near += behind;
        const std::vector<glm::vec4> clip(v, v + 3);
        const auto engine = hit_counts(clip, {0, 1, 2});
        ASSERT_EQ(engine, reference_of_clipped(v[0], v[1], v[2])) << "triangle " << i;
    }
    EXPECT_GT(crossing_near, 100);
    EXPECT_GT(crossing_w0, 100);
}

TEST(Clipping, GrazingTriangleAcrossWZeroStaysOnItsSide) {
    // Nearly edge-on to the camera and crossing w = 0: naive projection would wrap it to the
    // other side of the screen. The clipped coverage lies in the half that is in front.
    const glm::vec4 a(0.3f, 0.1f, -0.2f, 1.0f), b(0.31f, 0.12f, 0.5f, -1e-3f), c(0.32f, 0.08f, 0.4f, 2.0f);
    const auto hits = hit_counts({a, b, c}, {0, 1, 2});
    EXPECT_EQ(hits, reference_of_clipped(a, b, c));
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW / 2 - 2; ++x) EXPECT_EQ(hits[static_cast<std::size_t>(y) * kW + x], 0) << x << "," << y;
}

TEST(Clipping, ClippedVerticesLieOnThePlaneAndOnTheOriginalEdges) {
    Pcg32 rng(3);
    auto u = [&] { return rng.next_float() * 2.0f - 1.0f; };
    const raster::ClipPlanes planes{8.0f, 8.0f};
    double worst_plane = 0;
    for (int i = 0; i < 2000; ++i) {
        raster::ClipScratch s;
        for (int k = 0; k < 3; ++k) s.in.push_back({glm::vec4(u() * 20, u() * 20, u() * 3, u() * 2), 0});
        const auto original = s.in;
        raster::clip_polygon(s, 0, planes);
        for (const auto& v : s.in) {
            const glm::dvec4 p(v.clip);
            // Inside every plane, up to float rounding of the stored vertex.
            const double tol = 1e-6 * (std::fabs(p.w) + std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z));
            EXPECT_GE(p.z + p.w, -tol);
            EXPECT_GE(p.w - p.z, -tol);
            EXPECT_GE(8 * p.w - std::fabs(p.x), -8 * tol);
            EXPECT_GE(8 * p.w - std::fabs(p.y), -8 * tol);
            EXPECT_GT(p.w, 0.0);
            worst_plane = std::max(worst_plane, -(p.z + p.w) / (std::fabs(p.w) + 1e-30));
            // On the plane spanned by the original triangle in homogeneous space? Clipping is
            // linear interpolation, so the vertex is an affine combination of the originals:
            // check it lies in their span (the 3x3 minors of [v0 v1 v2 p] vanish).
            const glm::dvec4 a(original[0].clip), b(original[1].clip), c(original[2].clip);
            const glm::dmat3 m(glm::dvec3(b - a), glm::dvec3(c - a), glm::dvec3(p - a));
            const double scale = glm::length(glm::dvec3(b - a)) * glm::length(glm::dvec3(c - a)) * glm::length(glm::dvec3(p - a)) + 1e-30;
            EXPECT_LT(std::fabs(glm::determinant(m)) / scale, 1e-5);
        }
    }
    EXPECT_LT(worst_plane, 1e-6);
}

}  // namespace
}  // namespace tessera
