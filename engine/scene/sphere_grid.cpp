#include "scene/sphere_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/ext/matrix_transform.hpp>

#include "scene/cornell.hpp"

namespace tessera {
namespace {

// A unit UV sphere: a vertex at each pole and `slices` on each of the stacks - 1 rings
// between, with outward normals (the position itself), wound counter-clockwise seen from
// outside (glTF's front faces).
Mesh uv_sphere(int slices, int stacks) {
    Mesh m;
    m.name = "sphere";
    m.material = 0;  // the box's white
    const double pi = 3.14159265358979323846;
    auto add = [&](double theta, double phi) {
        const glm::vec3 p(static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                          static_cast<float>(-std::sin(theta) * std::sin(phi)));
        m.positions.push_back(p);
        m.normals.push_back(p);
    };
    add(0.0, 0.0);  // north pole: vertex 0
    for (int r = 1; r < stacks; ++r)
        for (int s = 0; s < slices; ++s) add(pi * r / stacks, 2.0 * pi * s / slices);
    add(pi, 0.0);  // south pole: the last vertex
    const auto ring = [&](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * slices + (s % slices)); };
    const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
    for (int s = 0; s < slices; ++s) m.indices.insert(m.indices.end(), {0u, ring(1, s), ring(1, s + 1)});
    for (int r = 1; r + 1 < stacks; ++r)
        for (int s = 0; s < slices; ++s)
            m.indices.insert(m.indices.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    for (int s = 0; s < slices; ++s) m.indices.insert(m.indices.end(), {ring(stacks - 1, s), south, ring(stacks - 1, s + 1)});
    return m;
}

}  // namespace

Scene make_sphere_grid(int per_axis, int slices, int stacks) {
    if (per_axis < 1 || per_axis > kMaxSphereGridPerAxis || slices < 3 || slices > 1024 || stacks < 2 || stacks > 1024)
        throw std::invalid_argument("make_sphere_grid: per_axis in [1, kMaxSphereGridPerAxis], slices in [3, 1024], stacks in [2, 1024]");
    Scene scene = make_cornell_box();
    scene.source = "spheres_grid";
    const int sphere = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(uv_sphere(slices, stacks));
    // Cell centres of a per_axis^3 grid filling the box's interior (its smallest extents: the
    // box is not quite a cuboid), each sphere 0.35 of a cell in radius.
    const glm::dvec3 box(0.5496, 0.5488, 0.5592);
    const glm::dvec3 cell = box / static_cast<double>(per_axis);
    const double radius = 0.35 * std::min({cell.x, cell.y, cell.z});
    for (int i = 0; i < per_axis; ++i)
        for (int j = 0; j < per_axis; ++j)
            for (int k = 0; k < per_axis; ++k) {
                const glm::dvec3 c = (glm::dvec3(i, j, k) + 0.5) * cell;
                const glm::dmat4 world = glm::scale(glm::translate(glm::dmat4(1.0), c), glm::dvec3(radius));
                scene.instances.push_back({sphere, world, "sphere_" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k)});
            }
    return scene;
}

}  // namespace tessera
