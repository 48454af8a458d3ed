#include "scene/tangents.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>

#include <glm/geometric.hpp>

namespace tessera {
namespace {

struct TriangleFrame {
    glm::vec3 tangent{0.0f};  // dP/du, unnormalised; zero where the UVs have no area
    bool positive = true;     // orientation: the sign of the UV area
};

TriangleFrame triangle_frame(const Mesh& m, const std::uint32_t* v) {
    const glm::vec3 p0 = m.positions[v[0]], p1 = m.positions[v[1]], p2 = m.positions[v[2]];
    const glm::vec2 t0 = m.uv0[v[0]], t1 = m.uv0[v[1]], t2 = m.uv0[v[2]];
    const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    const glm::vec2 d1 = t1 - t0, d2 = t2 - t0;
    const float area = d1.x * d2.y - d2.x * d1.y;
    TriangleFrame f;
    // MikkTSpace's UVs have v up (OpenGL's texture origin, bottom left); glTF's have v down
    // (3.8.4.1: the origin is the image's top left), which mirrors every triangle's UV area.
    f.positive = area <= 0.0f;
    if (area != 0.0f && std::isfinite(area)) f.tangent = (e1 * d2.y - e2 * d1.y) / area;
    if (!std::isfinite(f.tangent.x) || !std::isfinite(f.tangent.y) || !std::isfinite(f.tangent.z)) f.tangent = glm::vec3(0.0f);
    return f;
}

glm::vec3 project(glm::vec3 v, glm::vec3 n) { return v - n * glm::dot(n, v); }

glm::vec3 unit_or_zero(glm::vec3 v) {
    const float len = glm::length(v);
    return len > 1e-20f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

// Any unit vector orthogonal to n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
glm::vec3 any_orthogonal(glm::vec3 n) {
    const float s = std::copysign(1.0f, n.z);
    const float a = -1.0f / (s + n.z), b = n.x * n.y * a;
    return {1.0f + s * n.x * n.x * a, s * b, -s * n.x};
}

// Rule 1: the same position, normal and UV is the same vertex.
std::vector<std::uint32_t> weld(const Mesh& m) {
    using Key = std::array<float, 8>;
    std::map<Key, std::uint32_t> first;
    std::vector<std::uint32_t> out(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const Key k{m.positions[i].x, m.positions[i].y, m.positions[i].z, m.normals[i].x,
                    m.normals[i].y,   m.normals[i].z,   m.uv0[i].x,       m.uv0[i].y};
        out[i] = first.emplace(k, static_cast<std::uint32_t>(i)).first->second;
    }
    return out;
}

std::size_t find(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

void generate_tangents(Mesh& mesh) {
    const std::size_t corners = mesh.indices.size() / 3 * 3;
    const std::vector<std::uint32_t> welded = weld(mesh);
    std::vector<TriangleFrame> frames(corners / 3);
    for (std::size_t t = 0; t < frames.size(); ++t) frames[t] = triangle_frame(mesh, &mesh.indices[3 * t]);

    // The corners of each welded vertex.
    std::vector<std::vector<std::size_t>> at(mesh.positions.size());
    for (std::size_t c = 0; c < corners; ++c) at[welded[mesh.indices[c]]].push_back(c);

    // Rule 4: group a vertex's corners by orientation and shared edges (union-find).
    std::vector<std::size_t> group(corners);
    std::iota(group.begin(), group.end(), std::size_t{0});
    for (const auto& cs : at) {
        for (std::size_t i = 0; i < cs.size(); ++i)
            for (std::size_t j = i + 1; j < cs.size(); ++j) {
                const std::size_t ta = cs[i] / 3, tb = cs[j] / 3;
                if (frames[ta].positive != frames[tb].positive) continue;
                bool shared = false;  // another welded vertex in both triangles: an edge at this vertex
                for (int a = 0; a < 3 && !shared; ++a)
                    for (int b = 0; b < 3 && !shared; ++b) {
                        const std::size_t ca = 3 * ta + static_cast<std::size_t>(a), cb = 3 * tb + static_cast<std::size_t>(b);
                        shared = ca != cs[i] && cb != cs[j] && welded[mesh.indices[ca]] == welded[mesh.indices[cb]];
                    }
                if (shared) group[find(group, cs[i])] = find(group, cs[j]);
            }
    }

    // Rule 3: each corner's projected, angle-weighted tangent, summed per group.
    std::vector<glm::vec3> sum(corners, glm::vec3(0.0f));
    for (std::size_t c = 0; c < corners; ++c) {
        const std::size_t t = c / 3, k = c % 3;
        const std::uint32_t v = mesh.indices[c];
        const glm::vec3 n = unit_or_zero(mesh.normals[v]);
        const glm::vec3 p = mesh.positions[v];
        const glm::vec3 a = unit_or_zero(project(mesh.positions[mesh.indices[3 * t + (k + 1) % 3]] - p, n));
        const glm::vec3 b = unit_or_zero(project(mesh.positions[mesh.indices[3 * t + (k + 2) % 3]] - p, n));
        const float angle = std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
        sum[find(group, c)] += unit_or_zero(project(frames[t].tangent, n)) * angle;
    }

    // Rule 5: one output vertex per (vertex index, group).
    std::map<std::pair<std::uint32_t, std::size_t>, std::uint32_t> split;
    Mesh out = mesh;
    out.tangents.assign(mesh.positions.size(), glm::vec4(0.0f));
    std::vector<char> used(mesh.positions.size(), 0);
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = mesh.indices[c];
        const std::size_t g = find(group, c);
        const glm::vec3 n = unit_or_zero(mesh.normals[v]);
        glm::vec3 t = unit_or_zero(project(sum[g], n));
        if (t == glm::vec3(0.0f)) t = n == glm::vec3(0.0f) ? glm::vec3(1.0f, 0.0f, 0.0f) : any_orthogonal(n);
        const glm::vec4 tangent(t, frames[c / 3].positive ? 1.0f : -1.0f);
        auto [it, fresh] = split.emplace(std::make_pair(v, g), v);
        if (fresh) {
            if (used[v]) {  // this index already serves another group: a copy of the vertex
                it->second = static_cast<std::uint32_t>(out.positions.size());
                out.positions.push_back(mesh.positions[v]);
                out.normals.push_back(mesh.normals[v]);
                out.uv0.push_back(mesh.uv0[v]);
                if (!mesh.colors0.empty()) out.colors0.push_back(mesh.colors0[v]);
                out.tangents.push_back(tangent);
            } else {
                used[v] = 1;
                out.tangents[v] = tangent;
            }
        }
        out.indices[c] = it->second;
    }
    mesh = std::move(out);
}

}  // namespace tessera
