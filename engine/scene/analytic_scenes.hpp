#pragma once
// Scenes with known answers for the reference and AO tests: planes built directly in the
// scene model (no file), and a camera aimed with lookAt.
#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.hpp"

namespace tessera::test {

// A quad with corners o, o + u, o + u + v, o + v, front face (counter-clockwise) toward u x v.
inline void add_quad(Scene& scene, glm::vec3 o, glm::vec3 u, glm::vec3 v, int material = -1) {
    Mesh m;
    m.name = "quad" + std::to_string(scene.meshes.size());
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    for (const glm::vec3& p : {o, o + u, o + u + v, o + v}) {
        m.positions.push_back(p);
        m.normals.push_back(n);
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    scene.meshes.push_back(m);
    scene.instances.push_back({static_cast<int>(scene.meshes.size()) - 1, glm::dmat4(1.0), m.name});
}

inline Camera look_at(glm::vec3 eye, glm::vec3 target, float yfov_degrees = 60.0f) {
    Camera c;
    c.name = "test";
    c.yfov = glm::radians(yfov_degrees);
    c.znear = 0.01f;
    c.zfar = 1000.0f;
    const glm::vec3 up = std::fabs(glm::normalize(target - eye).y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    c.world = glm::inverse(glm::lookAt(glm::dvec3(eye), glm::dvec3(target), glm::dvec3(up)));
    return c;
}

// A floor (y = 0, facing +y, x >= 0) meeting a wall (x = 0, facing +x, y >= 0), both 50 m wide:
// infinite next to a 0.5 m AO radius.
inline Scene floor_and_wall() {
    Scene s;
    s.source = "floor_and_wall";
    add_quad(s, {0, 0, 25}, {50, 0, 0}, {0, 0, -50});
    add_quad(s, {0, 0, -25}, {0, 50, 0}, {0, 0, 50});
    s.cameras.push_back(look_at({1.0f, 0.8f, 1.0f}, {0.1f, 0.1f, 0.0f}));
    return s;
}

// A UV sphere of `segments` x `rings` quads, front faces (and normals) pointing inward.
inline Mesh inward_sphere(float radius, int segments, int rings) {
    Mesh m;
    m.name = "sphere";
    for (int r = 0; r <= rings; ++r)
        for (int sgm = 0; sgm <= segments; ++sgm) {
            const float theta = 3.14159265f * static_cast<float>(r) / static_cast<float>(rings);
            const float phi = 2.0f * 3.14159265f * static_cast<float>(sgm) / static_cast<float>(segments);
            const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            m.positions.push_back(d * radius);
            m.normals.push_back(-d);
        }
    const auto at = [&](int r, int sgm) { return static_cast<std::uint32_t>(r * (segments + 1) + sgm); };
    for (int r = 0; r < rings; ++r)
        for (int sgm = 0; sgm < segments; ++sgm) {
            // Counter-clockwise seen from the centre.
            m.indices.insert(m.indices.end(), {at(r, sgm), at(r + 1, sgm), at(r, sgm + 1)});
            m.indices.insert(m.indices.end(), {at(r + 1, sgm), at(r + 1, sgm + 1), at(r, sgm + 1)});
        }
    return m;
}

// The cosine-weighted AO of a point at distance d from an infinite plane perpendicular to its
// own, with rays bounded by R: 1 - (acos(a) - a sqrt(1 - a^2)) / pi, a = d / R, if a < 1.
// (Malley: cosine-weighted directions project to a uniform unit disk; the occluded ones are
// the disk's segment beyond x = a.)
inline double floor_wall_ao(double d, double radius) {
    const double a = d / radius;
    if (a >= 1.0) return 1.0;
    return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / 3.14159265358979323846;
}

}  // namespace tessera::test
