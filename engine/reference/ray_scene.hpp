#pragma once
// The scene as Embree sees it, for the ray-traced references (ground-truth AO and the path
// tracer). Owns the Embree device and BVH; every instance's triangles are transformed to world
// space once, so a hit's position, normals and texture coordinates come from world data.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.hpp"

namespace tessera::reference {

struct RayHit {
    bool hit = false;
    float t = 0.0f;
    glm::vec3 position{0.0f};
    glm::vec3 geometric_normal{0.0f};  // unit, counter-clockwise front face (glTF's)
    glm::vec3 shading_normal{0.0f};    // unit, interpolated vertex normal
    glm::vec2 uv{0.0f};
    bool has_uv = false;               // the mesh has TEXCOORD_0
    glm::vec4 color0{1.0f};            // COLOR_0, white where the mesh has none
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // world space, w the bitangent's sign
    bool has_tangent = false;          // the mesh has tangents (its material a normal map)
    int material = -1;                 // index into Scene::materials, -1 = default
    std::uint32_t instance = 0;
    std::uint32_t triangle = 0;
};

// One world-space triangle list per scene instance.
struct WorldMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uv0;
    std::vector<glm::vec4> colors0;
    std::vector<glm::vec4> tangents;  // w times the placement's handedness
    std::vector<std::uint32_t> indices;
    int material = -1;
};

// What can block an ambient-occlusion ray: the whole scene (RayScene), or only the part of it a
// depth buffer sees (reference/visible_occluders.hpp), so one estimator measures both.
class Occluders {
public:
    virtual ~Occluders() = default;
    // Whether anything that counts lies along origin + t dir, t in (tnear, tfar). Thread-safe.
    virtual bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const = 0;
};

class RayScene : public Occluders {
public:
    explicit RayScene(const Scene& scene);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    // The closest hit along origin + t dir, t in (tnear, tfar). Thread-safe.
    RayHit intersect(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const;
    // Whether anything lies along origin + t dir, t in (tnear, tfar). Thread-safe.
    bool occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const override;

    const std::vector<WorldMesh>& meshes() const { return meshes_; }
    const Scene& scene() const { return scene_; }

private:
    struct Embree;
    const Scene& scene_;
    std::vector<WorldMesh> meshes_;
    std::unique_ptr<Embree> embree_;
};

}  // namespace tessera::reference
