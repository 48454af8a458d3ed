#include "reference/ray_scene.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/error.hpp"

namespace tessera::reference {

struct RayScene::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Embree() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

WorldMesh to_world(const Mesh& mesh, const MeshInstance& inst, std::size_t material_count) {
    WorldMesh w;
    w.material = mesh.material >= 0 && static_cast<std::size_t>(mesh.material) < material_count ? mesh.material : -1;
    w.indices = mesh.indices;
    w.uv0 = mesh.uv0;
    w.colors0 = mesh.colors0;
    // Normals transform by the inverse transpose; a mirroring transform flips the winding,
    // which is undone below so the front face stays counter-clockwise (glTF 3.7.4).
    const glm::mat3 linear(glm::dmat3(inst.world));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    w.positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) w.positions.push_back(glm::vec3(inst.world * glm::dvec4(glm::dvec3(p), 1.0)));
    w.normals.reserve(mesh.normals.size());
    for (const glm::vec3& n : mesh.normals) {
        const glm::vec3 t = normal_matrix * n;
        const float len = glm::length(t);
        w.normals.push_back(len > 0.0f ? t / len : glm::vec3(0.0f, 0.0f, 1.0f));
    }
    // Tangents lie in the surface and transform as positions do; a mirror turns the bitangent.
    const float handedness = inst.mirrored() ? -1.0f : 1.0f;
    for (const glm::vec4& t : mesh.tangents) w.tangents.emplace_back(linear * glm::vec3(t), t.w * handedness);
    if (inst.mirrored())
        for (std::size_t i = 0; i + 2 < w.indices.size(); i += 3) std::swap(w.indices[i + 1], w.indices[i + 2]);
    return w;
}

void check_device(RTCDevice device, const char* what) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) throw InputError(std::string("Embree: ") + what + " failed (error " + std::to_string(e) + ")");
}

RTCRay make_ray(const glm::vec3& o, const glm::vec3& d, float tnear, float tfar) {
    RTCRay r{};
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
    r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tnear = tnear;
    r.tfar = tfar;
    r.mask = 0xFFFFFFFFu;
    r.time = 0.0f;
    r.flags = 0;
    return r;
}

}  // namespace

RayScene::RayScene(const Scene& scene) : scene_(scene), embree_(std::make_unique<Embree>()) {
    for (const MeshInstance& inst : scene.instances)
        meshes_.push_back(to_world(scene.meshes[static_cast<std::size_t>(inst.mesh)], inst, scene.materials.size()));
    embree_->device = rtcNewDevice(nullptr);
    if (!embree_->device) throw InputError("Embree: could not create a device");
    embree_->scene = rtcNewScene(embree_->device);
    // Robust mode: no missed hits on edges shared by two triangles (the reference must not
    // leak rays through cracks the rasterizer does not have).
    rtcSetSceneFlags(embree_->scene, RTC_SCENE_FLAG_ROBUST);
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
        const WorldMesh& m = meshes_[i];
        RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree reads 16 bytes from the last float3 (its SIMD loads), hence the extra padding.
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                              3 * sizeof(float), m.positions.size() + 1));
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), m.indices.size() / 3));
        check_device(embree_->device, "allocating geometry");
        std::memcpy(v, m.positions.data(), m.positions.size() * sizeof(glm::vec3));
        std::memcpy(idx, m.indices.data(), (m.indices.size() / 3) * 3 * sizeof(unsigned));
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(embree_->scene, g, static_cast<unsigned>(i));
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(embree_->scene);
    check_device(embree_->device, "building the BVH");
}

RayScene::~RayScene() = default;

RayHit RayScene::intersect(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray = make_ray(origin, dir, tnear, tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(embree_->scene, &ctx, &rh);
    RayHit h;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    const WorldMesh& m = meshes_[rh.hit.geomID];
    const std::uint32_t* tri = &m.indices[3 * static_cast<std::size_t>(rh.hit.primID)];
    const float b1 = rh.hit.u, b2 = rh.hit.v, b0 = 1.0f - b1 - b2;
    const glm::vec3 &p0 = m.positions[tri[0]], &p1 = m.positions[tri[1]], &p2 = m.positions[tri[2]];
    h.hit = true;
    h.t = rh.ray.tfar;
    h.position = origin + dir * h.t;
    const glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);
    const float ng_len = glm::length(ng);
    h.geometric_normal = ng_len > 0.0f ? ng / ng_len : glm::vec3(0.0f, 0.0f, 1.0f);
    const glm::vec3 ns = m.normals[tri[0]] * b0 + m.normals[tri[1]] * b1 + m.normals[tri[2]] * b2;
    const float ns_len = glm::length(ns);
    h.shading_normal = ns_len > 0.0f ? ns / ns_len : h.geometric_normal;
    h.has_uv = !m.uv0.empty();
    if (h.has_uv) h.uv = m.uv0[tri[0]] * b0 + m.uv0[tri[1]] * b1 + m.uv0[tri[2]] * b2;
    if (!m.colors0.empty()) h.color0 = m.colors0[tri[0]] * b0 + m.colors0[tri[1]] * b1 + m.colors0[tri[2]] * b2;
    h.has_tangent = !m.tangents.empty();
    if (h.has_tangent)
        h.tangent = glm::vec4(glm::vec3(m.tangents[tri[0]]) * b0 + glm::vec3(m.tangents[tri[1]]) * b1 + glm::vec3(m.tangents[tri[2]]) * b2,
                              m.tangents[tri[0]].w);
    h.material = m.material;
    h.instance = rh.hit.geomID;
    h.triangle = rh.hit.primID;
    return h;
}

bool RayScene::occluded(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r = make_ray(origin, dir, tnear, tfar);
    rtcOccluded1(embree_->scene, &ctx, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace tessera::reference
