// Case 8 through a glTF file: the Cornell box with every node 10^5 m from the origin, each
// at its own decimal offset (JSON doubles that float cannot hold), against the same file at
// the origin. The loader composes nodes and the camera in double (scene.hpp, MeshInstance),
// so what reaches the rasterizer is the same model-view to float precision.
#include <glm/gtc/matrix_transform.hpp>

#include "../unit/gltf_builder.hpp"
#include "numerics_helpers.hpp"
#include "scene/cornell.hpp"
#include "scene/gltf_loader.hpp"

namespace tessera::numerics {
namespace {

// The built-in Cornell box written as glTF: a root node whose matrix moves everything by
// `offset`; under it one TRS node per part, each shifted by a fraction of a millimetre of its
// own and turned by a small angle about its corner, and the camera at its eye.
std::string cornell_gltf(const glm::dvec3& offset, const std::string& name) {
    const Scene box = make_cornell_box();
    test::GltfBuilder b;
    std::vector<int> children;
    for (std::size_t i = 0; i < box.instances.size(); ++i) {
        const Mesh& m = box.meshes[static_cast<std::size_t>(box.instances[i].mesh)];
        std::vector<float> pos, nrm;
        for (const glm::vec3& p : m.positions) pos.insert(pos.end(), {p.x, p.y, p.z});
        for (const glm::vec3& n : m.normals) nrm.insert(nrm.end(), {n.x, n.y, n.z});
        const int pa = b.positions(pos), na = b.accessor(nrm, 5126, "VEC3", m.normals.size());
        const int ia = b.accessor(m.indices, 5125, "SCALAR", m.indices.size());
        const int mesh = b.mesh({{"attributes", {{"POSITION", pa}, {"NORMAL", na}}}, {"indices", ia}});
        const double own = 0.0017 * static_cast<double>(i + 1) / 3.0;  // 0.57 mm steps: not float-exact
        const double half = 0.5 * own;  // a rotation of `own` radians about Y, as a quaternion
        children.push_back(b.node({{"mesh", mesh}, {"translation", {own, -own, half}},
                                   {"rotation", {0, std::sin(half), 0, std::cos(half)}}}, false));
    }
    const Camera& c = box.cameras.front();
    b.doc["cameras"] = nlohmann::json::array(
        {{{"type", "perspective"}, {"perspective", {{"yfov", c.yfov}, {"znear", c.znear}, {"zfar", c.zfar}}}}});
    const glm::dvec3 eye(c.world[3]);
    // The Cornell camera looks down +Z: its local -Z turned half a turn about Y.
    children.push_back(b.node({{"camera", 0}, {"rotation", {0, 1, 0, 0}}, {"translation", {eye.x, eye.y, eye.z}}}, false));
    b.node({{"children", children}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, offset.x, offset.y, offset.z, 1}}});
    return b.write(name);
}

TEST(Extreme, C08_CornellBoxFromGltfFarFromTheOrigin) {
    const Scene near = load_gltf(cornell_gltf(glm::dvec3(0.0), "cornell_origin.gltf"));
    const Scene far = load_gltf(cornell_gltf(glm::dvec3(100000.123456789, 30000.987654321, -70000.271828183), "cornell_far.gltf"));
    RenderSettings r = settings(160, 120);
    r.outputs = {"position"};
    const FrameResult a = render_frame(near, r), b = render_frame(far, r);
    r.camera_relative = false;
    const FrameResult f = render_frame(far, r);
    int covered = 0, changed = 0, changed_float = 0;
    double worst = 0, worst_float = 0;
    for (std::size_t i = 0; i < a.buffers.position->texels().size(); ++i) {
        const glm::vec4 p = a.buffers.position->texels()[i], q = b.buffers.position->texels()[i],
                        g = f.buffers.position->texels()[i];
        covered += p.w != 0.0f;
        changed += (p.w != 0.0f) != (q.w != 0.0f);
        changed_float += (p.w != 0.0f) != (g.w != 0.0f);
        if (p.w != 0.0f && q.w != 0.0f) worst = std::max(worst, static_cast<double>(glm::length(glm::vec3(p) - glm::vec3(q))));
        if (p.w != 0.0f && g.w != 0.0f)
            worst_float = std::max(worst_float, static_cast<double>(glm::length(glm::vec3(p) - glm::vec3(g))));
    }
    ASSERT_GT(covered, 10000);
    EXPECT_EQ(changed, 0) << "pixels whose coverage changed 1e5 m from the origin";
    EXPECT_LT(worst, 1e-6) << "view-space metres";
    EXPECT_GT(changed_float, 0) << "the float model-view should show the error this case guards against";
    figure("c08_cornell_gltf_far_coverage_changed", "camera-relative " + std::to_string(changed) + " of " +
                                                        std::to_string(covered) + " covered pixels, float model-view " +
                                                        std::to_string(changed_float));
    figure("c08_cornell_gltf_far_view_error_m", "camera-relative " + num(worst) + ", float model-view " + num(worst_float));
}

}  // namespace
}  // namespace tessera::numerics
