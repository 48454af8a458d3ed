#include "scene/textured_plane.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "core/color.hpp"
#include "scene/mip_chain.hpp"

namespace tessera {
namespace {

constexpr int kTexels = 256;
constexpr float kHalfWidth = 1000.0f, kDepth = 2000.0f;  // metres
constexpr float kRepeat = 2.0f;                            // metres per copy of the texture
constexpr int kGrid = 32;                                  // quads per side

// High contrast at every scale a filter must handle: 16-texel checks (what aliases into
// moire far away), one-texel lines (what nearest sampling drops or doubles), and a hue that
// changes across the texture (what shows the wrong level as a shift in colour).
Texture pattern() {
    Texture t;
    t.name = "plane_pattern";
    t.width = t.height = kTexels;
    for (int y = 0; y < kTexels; ++y)
        for (int x = 0; x < kTexels; ++x) {
            const bool check = ((x / 16) + (y / 16)) % 2 == 0;
            const bool line = x % 32 == 0 || y % 32 == 0;
            const float s = static_cast<float>(x) / (kTexels - 1), r = static_cast<float>(y) / (kTexels - 1);
            glm::vec3 srgb = check ? glm::vec3(0.9f, 0.85f, 0.7f) : glm::vec3(0.15f + 0.5f * s, 0.2f, 0.35f + 0.5f * r);
            if (line) srgb = glm::vec3(0.05f);
            t.texels.emplace_back(srgb_to_linear(srgb.r), srgb_to_linear(srgb.g), srgb_to_linear(srgb.b), 1.0f);
        }
    build_mip_chain(t);
    return t;
}

}  // namespace

Scene make_textured_plane() {
    Scene s;
    s.source = "plane";
    s.textures.push_back(pattern());
    Material m;
    m.name = "ground";
    m.base_color_texture = 0;
    s.materials.push_back(m);
    // A grid of quads rather than two triangles: each triangle's UVs stay small enough after
    // rebasing to keep their fraction, as a real terrain mesh's would.
    Mesh ground;
    ground.name = "ground";
    for (int j = 0; j <= kGrid; ++j)
        for (int i = 0; i <= kGrid; ++i) {
            const float x = -kHalfWidth + 2.0f * kHalfWidth * static_cast<float>(i) / kGrid;
            const float z = -kDepth * static_cast<float>(j) / kGrid;
            ground.positions.emplace_back(x, 0.0f, z);
            ground.normals.emplace_back(0.0f, 1.0f, 0.0f);
            ground.uv0.emplace_back(x / kRepeat, -z / kRepeat);
        }
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const auto v = static_cast<std::uint32_t>(j * (kGrid + 1) + i), up = v + kGrid + 1;
            // Counter-clockwise seen from above (+y).
            ground.indices.insert(ground.indices.end(), {v, v + 1, up + 1, v, up + 1, up});
        }
    ground.material = 0;
    s.meshes.push_back(ground);
    s.instances.push_back({0, glm::dmat4(1.0), "ground"});
    Camera c;
    c.name = "eye_height";
    c.yfov = glm::radians(50.0f);
    c.znear = 0.1f;
    c.zfar = 5000.0f;
    // 1.6 m above the ground, looking 8 degrees down: the horizon about a third of the way down.
    c.world = glm::inverse(glm::lookAt(glm::dvec3(0.0, 1.6, 0.0), glm::dvec3(0.0, 1.6 - std::tan(glm::radians(8.0)), -1.0),
                                       glm::dvec3(0.0, 1.0, 0.0)));
    s.cameras.push_back(c);
    return s;
}

}  // namespace tessera
