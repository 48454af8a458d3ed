// The rasterizer: coverage against a brute-force reference with the same snapping and
// top-left rule, watertight shared edges, culling, perspective-correct interpolation.
#include <map>
#include <mutex>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "raster/rasterizer.hpp"

namespace tessera {
namespace {

using raster::CullMode;

struct Capture {
    std::map<std::pair<int, int>, int> hits;
    std::map<std::pair<int, int>, float> varying0;
};

// Draws triangles given in clip space (one draw call each, each nearer than the last so the
// depth test never hides a second hit) and counts the fragments per pixel.
Capture draw(const std::vector<glm::vec4>& clip, const std::vector<std::uint32_t>& idx, int w, int h, int tile,
             unsigned threads, CullMode cull = CullMode::None, const std::vector<float>& varyings = {}) {
    ThreadPool pool(threads);
    const int nv = varyings.empty() ? 0 : 1;
    raster::Rasterizer r({w, h}, tile, nv, pool);
    std::vector<glm::vec4> c = clip;
    for (std::size_t t = 0; t < idx.size() / 3; ++t) {
        std::vector<std::uint32_t> one(idx.begin() + static_cast<std::ptrdiff_t>(3 * t),
                                       idx.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
        std::vector<glm::vec4> pos = c;
        for (auto i : one) pos[i].z = (0.9f - 1e-4f * static_cast<float>(t)) * pos[i].w;
        r.draw(static_cast<std::uint32_t>(t), {pos, varyings, one, cull});
    }
    ImageR32F depth(w, h, 1.0f);
    Capture cap;
    std::mutex mutex;  // tiles run concurrently; the map is shared
    r.execute(depth, [&](const raster::Fragment& f) {
        std::lock_guard lock(mutex);
        ++cap.hits[{f.x, f.y}];
        if (nv) cap.varying0[{f.x, f.y}] = f.varyings[0];
    });
    return cap;
}

// The reference: every pixel centre tested with exact 64-bit arithmetic, written
// independently of the engine's incremental walk.
std::map<std::pair<int, int>, int> reference(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int w, int h) {
    auto snap = [](double v) { return static_cast<std::int64_t>(std::nearbyint(v * 256.0)); };
    std::int64_t X[3], Y[3];
    const glm::vec4* v[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
        X[i] = snap((static_cast<double>(v[i]->x) / v[i]->w * 0.5 + 0.5) * w);
        Y[i] = snap((0.5 - static_cast<double>(v[i]->y) / v[i]->w * 0.5) * h);
    }
    std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
    std::map<std::pair<int, int>, int> out;
    if (area == 0) return out;
    if (area < 0) {
        std::swap(X[1], X[2]);
        std::swap(Y[1], Y[2]);
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::int64_t px = 256 * x + 128, py = 256 * y + 128;
            bool inside = true;
            for (int e = 0; e < 3; ++e) {
                const int i = (e + 1) % 3, j = (e + 2) % 3;
                const std::int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
                const std::int64_t E = dx * (py - Y[i]) - dy * (px - X[i]);
                const bool top_left = dy < 0 || (dy == 0 && dx > 0);
                inside = inside && (E > 0 || (E == 0 && top_left));
            }
            if (inside) out[{x, y}] = 1;
        }
    return out;
}

TEST(Rasterizer, CoverageEqualsTheExactReferenceForRandomTriangles) {
    Pcg32 rng(7);
    const int w = 61, h = 47;  // odd sizes: partial tiles on both axes
    auto coord = [&](float span) { return (rng.next_float() * 2.0f - 1.0f) * span; };
    for (int trial = 0; trial < 300; ++trial) {
        glm::vec4 v[3];
        const int kind = trial % 4;
        for (auto& p : v) {
            if (kind == 0) p = {coord(1.2f), coord(1.2f), 0, 1};           // ordinary, some off screen
            else if (kind == 1) p = {coord(0.05f), coord(0.05f), 0, 1};   // sub-pixel to few pixels
            else if (kind == 2) {                                          // on pixel centres / edges
                p = {(std::floor(rng.next_float() * w) + 0.5f * std::floor(rng.next_float() * 3)) / w * 2 - 1,
                     (std::floor(rng.next_float() * h) + 0.5f * std::floor(rng.next_float() * 3)) / h * 2 - 1, 0, 1};
            } else p = {coord(1.0f), coord(0.02f), 0, 1};                  // slivers
        }
        const auto cap = draw({v[0], v[1], v[2]}, {0, 1, 2}, w, h, 16, 2);
        const auto ref = reference(v[0], v[1], v[2], w, h);
        ASSERT_EQ(cap.hits, ref) << "trial " << trial;
    }
}

TEST(Rasterizer, SharedEdgesAreWatertightInAPerspectiveGrid) {
    // A 7x5 grid of quads in a tilted plane, seen in perspective, partly off screen.
    const int w = 97, h = 73, n = 7, m = 5;
    const glm::mat4 vp = glm::perspective(1.0f, static_cast<float>(w) / h, 0.1f, 100.0f) *
                         glm::lookAt(glm::vec3(0.3f, 1.7f, 2.2f), glm::vec3(0.1f, 0, 0), glm::vec3(0, 1, 0));
    std::vector<glm::vec4> clip;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -1.1f + 2.3f * i / n + 0.03f * ((i * 7 + j * 3) % 5);
            const float z = -1.0f + 2.1f * j / m + 0.02f * ((i * 3 + j * 5) % 4);
            clip.push_back(vp * glm::vec4(x, 0, z, 1));
        }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    const auto cap = draw(clip, idx, w, h, 16, 2);
    int covered = 0;
    for (const auto& [px, count] : cap.hits) {
        EXPECT_EQ(count, 1) << "pixel (" << px.first << ", " << px.second << ") hit " << count << " times";
        ++covered;
    }
    // The union's coverage: the same grid as 2 big triangles per row would differ, so compare
    // against the sum of per-triangle references instead.
    std::map<std::pair<int, int>, int> ref;
    for (std::size_t t = 0; t < idx.size(); t += 3)
        for (const auto& [px, c] : reference(clip[idx[t]], clip[idx[t + 1]], clip[idx[t + 2]], w, h)) ref[px] += c;
    EXPECT_EQ(cap.hits, ref);
    EXPECT_GT(covered, w * h / 4);
}

TEST(Rasterizer, BackFacesAreCulledAndZeroAreaIsDropped) {
    const std::vector<glm::vec4> ccw{{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
    EXPECT_FALSE(draw(ccw, {0, 1, 2}, 32, 32, 16, 0, CullMode::Back).hits.empty());
    EXPECT_TRUE(draw(ccw, {0, 2, 1}, 32, 32, 16, 0, CullMode::Back).hits.empty());
    EXPECT_FALSE(draw(ccw, {0, 2, 1}, 32, 32, 16, 0, CullMode::None).hits.empty());
    const std::vector<glm::vec4> line{{-0.5f, -0.5f, 0, 1}, {0, 0, 0, 1}, {0.5f, 0.5f, 0, 1}};
    EXPECT_TRUE(draw(line, {0, 1, 2}, 32, 32, 16, 0).hits.empty());
}

TEST(Rasterizer, VaryingsArePerspectiveCorrect) {
    // A plane tilted away from the camera; the varying is view-space x. At every fragment it
    // must equal x where the ray through the pixel centre meets the plane.
    const int w = 64, h = 48;
    const float aspect = static_cast<float>(w) / h, fov = 1.2f;
    const glm::mat4 proj = glm::perspective(fov, aspect, 0.1f, 50.0f);
    const std::vector<glm::vec3> view{{-2, -1, -1.5f}, {2, -1, -6}, {0, 2, -3}};
    std::vector<glm::vec4> clip;
    std::vector<float> vary;
    for (const auto& p : view) {
        clip.push_back(proj * glm::vec4(p, 1));
        vary.push_back(p.x);
    }
    const glm::vec3 n = glm::normalize(glm::cross(view[1] - view[0], view[2] - view[0]));
    const auto cap = draw(clip, {0, 1, 2}, w, h, 16, 1, CullMode::None, vary);
    ASSERT_GT(cap.varying0.size(), 100u);
    const float t = std::tan(fov / 2);
    double max_rel = 0;
    for (const auto& [px, value] : cap.varying0) {
        const float ndc_x = (px.first + 0.5f) / w * 2 - 1, ndc_y = 1 - (px.second + 0.5f) / h * 2;
        const glm::vec3 dir(ndc_x * t * aspect, ndc_y * t, -1.0f);
        const float s = glm::dot(n, view[0]) / glm::dot(n, dir);
        max_rel = std::max(max_rel, static_cast<double>(std::fabs(value - s * dir.x)));
    }
    // Snapping vertices to 1/256 pixel moves the plane slightly: 1e-3 scene units here.
    EXPECT_LT(max_rel, 1e-3);
}

}  // namespace
}  // namespace tessera
