#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace tessera {

glm::dmat4 Camera::view() const { return glm::inverse(world); }

glm::mat4 Camera::projection(float render_aspect, bool reversed_depth) const {
    // glTF 2.0 spec, "Projection Matrices" (column-major, OpenGL clip conventions).
    glm::mat4 p(0.0f);
    const float n = znear, f = zfar;
    if (type == Type::Orthographic) {
        p[0][0] = 1.0f / xmag;
        p[1][1] = 1.0f / ymag;
        p[3][3] = 1.0f;
        if (reversed_depth) {  // z_ndc = (f + z_view) / (f - n): 1 at the near plane, 0 at the far
            p[2][2] = 1.0f / (f - n);
            p[3][2] = f / (f - n);
        } else {
            p[2][2] = 2.0f / (n - f);
            p[3][2] = (f + n) / (n - f);
        }
        return p;
    }
    const float t = std::tan(0.5f * yfov);
    p[0][0] = 1.0f / (render_aspect * t);
    p[1][1] = 1.0f / t;
    p[2][3] = -1.0f;
    if (reversed_depth) {  // z_ndc = n (f - d) / (d (f - n)) at distance d; n / d when f is infinite
        const bool infinite = std::isinf(f);
        p[2][2] = infinite ? 0.0f : n / (f - n);
        p[3][2] = infinite ? n : n * f / (f - n);
        return p;
    }
    if (std::isinf(zfar)) {
        p[2][2] = -1.0f;
        p[3][2] = -2.0f * znear;
    } else {
        p[2][2] = (zfar + znear) / (znear - zfar);
        p[3][2] = 2.0f * zfar * znear / (znear - zfar);
    }
    return p;
}

Bounds Scene::world_bounds() const {
    Bounds b;
    for (const auto& inst : instances) {
        for (const auto& p : meshes[static_cast<std::size_t>(inst.mesh)].positions) {
            const glm::vec3 w = glm::vec3(inst.world * glm::dvec4(glm::dvec3(p), 1.0));
            if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
            b.min = glm::min(b.min, w);
            b.max = glm::max(b.max, w);
        }
    }
    return b;
}

bool MeshInstance::mirrored() const { return glm::determinant(glm::dmat3(world)) < 0.0; }

bool Scene::uses_textures() const {
    for (const auto& inst : instances) {
        const Mesh& m = meshes[static_cast<std::size_t>(inst.mesh)];
        const Material& mat = material_of(m);
        if ((mat.base_color_texture >= 0 || mat.emissive_texture >= 0 || mat.occlusion_texture >= 0 ||
             mat.metallic_roughness_texture >= 0 || mat.normal_texture >= 0) && !m.uv0.empty()) return true;
    }
    return false;
}

bool Scene::uses_vertex_colors() const {
    for (const auto& inst : instances)
        if (!meshes[static_cast<std::size_t>(inst.mesh)].colors0.empty()) return true;
    return false;
}

bool Scene::uses_occlusion() const {
    for (const auto& inst : instances) {
        const Mesh& m = meshes[static_cast<std::size_t>(inst.mesh)];
        if (material_of(m).occlusion_texture >= 0 && !m.uv0.empty()) return true;
    }
    return false;
}

bool Scene::uses_metallic_roughness() const {
    for (const auto& inst : instances)
        if (!material_of(meshes[static_cast<std::size_t>(inst.mesh)]).rough_dielectric()) return true;
    return false;
}

bool Scene::uses_normal_maps() const {
    for (const auto& inst : instances) {
        const Mesh& m = meshes[static_cast<std::size_t>(inst.mesh)];
        if (material_of(m).normal_texture >= 0 && !m.uv0.empty() && !m.tangents.empty()) return true;
    }
    return false;
}

bool Scene::uses_alpha(AlphaMode mode) const {
    for (const auto& inst : instances)
        if (material_of(meshes[static_cast<std::size_t>(inst.mesh)]).alpha_mode == mode) return true;
    return false;
}

bool Scene::uses_emission() const {
    for (const auto& inst : instances) {
        const glm::vec3 e = material_of(meshes[static_cast<std::size_t>(inst.mesh)]).emissive;
        if (e.x > 0.0f || e.y > 0.0f || e.z > 0.0f) return true;
    }
    return false;
}

const Material& Scene::material_of(const Mesh& mesh) const {
    static const Material default_material{};
    if (mesh.material < 0 || mesh.material >= static_cast<int>(materials.size())) return default_material;
    return materials[static_cast<std::size_t>(mesh.material)];
}

Camera default_camera(const Bounds& bounds) {
    Camera cam;
    cam.name = "default";
    glm::vec3 centre(0.0f);
    float radius = 1.0f;
    if (!bounds.empty()) {
        centre = 0.5f * (bounds.min + bounds.max);
        radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-6f);
    }
    cam.yfov = glm::radians(45.0f);
    // Distance at which the bounding sphere fits the vertical field of view (with 10 % margin).
    const float distance = 1.1f * radius / std::sin(0.5f * cam.yfov);
    cam.world = glm::translate(glm::dmat4(1.0), glm::dvec3(centre) + glm::dvec3(0.0, 0.0, distance));
    cam.znear = std::max(distance - 1.5f * radius, distance * 1e-3f);
    cam.zfar = distance + 1.5f * radius;
    return cam;
}

}  // namespace tessera
