#pragma once
// Small scenes built in code for the extreme-case tests, and checks every case shares.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "../unit/image_checks.hpp"
#include "pipeline/renderer.hpp"

namespace tessera::numerics {

// Prints a figure for docs/numerics.md and records it in the test's XML output.
inline void figure(const std::string& name, const std::string& value) {
    std::printf("FIGURE %s: %s\n", name.c_str(), value.c_str());
    testing::Test::RecordProperty(name, value);
}
inline std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

// A scene seen from the origin down -Z (view space = world space), no lights (headlight).
inline Scene view_space_scene() {
    Scene s;
    s.source = "numerics";
    Camera cam;
    cam.name = "origin";
    cam.znear = 0.1f;
    cam.zfar = 100.0f;
    cam.yfov = 0.8f;
    s.cameras.push_back(cam);
    return s;
}

// Adds a triangle list with one flat normal per triangle (from its winding).
inline void add_mesh(Scene& s, const std::vector<glm::vec3>& positions, std::vector<std::uint32_t> indices = {},
                     const std::vector<glm::vec2>& uv = {}, int material = -1, glm::dmat4 world = glm::dmat4(1.0)) {
    Mesh m;
    m.name = "mesh" + std::to_string(s.meshes.size());
    if (indices.empty())
        for (std::uint32_t i = 0; i < positions.size(); ++i) indices.push_back(i);
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3 a = positions[indices[t]], b = positions[indices[t + 1]], c = positions[indices[t + 2]];
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        n = len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = indices[t + static_cast<std::size_t>(k)];
            m.positions.push_back(positions[i]);
            m.normals.push_back(n);
            if (!uv.empty()) m.uv0.push_back(uv[i]);
            m.indices.push_back(static_cast<std::uint32_t>(m.indices.size()));
        }
    }
    m.material = material;
    s.meshes.push_back(std::move(m));
    s.instances.push_back({static_cast<int>(s.meshes.size()) - 1, world, ""});
}

inline RenderSettings settings(int w = 96, int h = 64, unsigned threads = 2) {
    RenderSettings r;
    r.width = w;
    r.height = h;
    r.threads = threads;
    r.tile = 16;
    return r;
}

inline int covered(const FrameResult& f) {
    int n = 0;
    for (const auto& p : f.buffers.position->texels()) n += p.w != 0.0f;
    return n;
}

// The checks every extreme case makes: no NaN or Inf in any buffer, AO in [0, 1].
inline void expect_sane(const FrameResult& f) {
    const FrameBuffers& b = f.buffers;
    using test::count_nonfinite;
    EXPECT_EQ(count_nonfinite(b.depth) + count_nonfinite(b.position) + count_nonfinite(b.normal) + count_nonfinite(b.ssao) +
                  count_nonfinite(b.ssao_blur) + count_nonfinite(b.lighting),
              0)
        << "NaN or Inf in a buffer";
    for (const auto* ao : {&b.ssao, &b.ssao_blur})
        if (*ao)
            for (float v : (*ao)->texels()) {
                ASSERT_GE(v, 0.0f);
                ASSERT_LE(v, 1.0f);
            }
}

}  // namespace tessera::numerics
