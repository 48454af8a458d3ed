#include "scene/cornell.hpp"

#include <array>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace tessera {
namespace {

using Quad = std::array<glm::vec3, 4>;

// Geometry in millimetres, vertex order as on the data page. The page gives 5 faces per
// block (no bottom) and no front wall; the camera looks in through the open side.
constexpr float kLightY = 548.7f;  // the page's 548.8 is the ceiling's height: lowered by
                                   // 0.1 mm so the light quad does not z-fight the ceiling.
const Quad kLight{{{343.0f, kLightY, 227.0f}, {343.0f, kLightY, 332.0f}, {213.0f, kLightY, 332.0f}, {213.0f, kLightY, 227.0f}}};
const Quad kFloor{{{552.8f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 559.2f}, {549.6f, 0.0f, 559.2f}}};
const Quad kCeiling{{{556.0f, 548.8f, 0.0f}, {556.0f, 548.8f, 559.2f}, {0.0f, 548.8f, 559.2f}, {0.0f, 548.8f, 0.0f}}};
const Quad kBackWall{{{549.6f, 0.0f, 559.2f}, {0.0f, 0.0f, 559.2f}, {0.0f, 548.8f, 559.2f}, {556.0f, 548.8f, 559.2f}}};
const Quad kRightWall{{{0.0f, 0.0f, 559.2f}, {0.0f, 0.0f, 0.0f}, {0.0f, 548.8f, 0.0f}, {0.0f, 548.8f, 559.2f}}};
// Not planar in the published data (x runs 552.8 -> 549.6 -> 556.0): each of its two
// triangles gets its own flat normal.
const Quad kLeftWall{{{552.8f, 0.0f, 0.0f}, {549.6f, 0.0f, 559.2f}, {556.0f, 548.8f, 559.2f}, {556.0f, 548.8f, 0.0f}}};
const std::array<Quad, 5> kShortBlock{{
    {{{130.0f, 165.0f, 65.0f}, {82.0f, 165.0f, 225.0f}, {240.0f, 165.0f, 272.0f}, {290.0f, 165.0f, 114.0f}}},
    {{{290.0f, 0.0f, 114.0f}, {290.0f, 165.0f, 114.0f}, {240.0f, 165.0f, 272.0f}, {240.0f, 0.0f, 272.0f}}},
    {{{130.0f, 0.0f, 65.0f}, {130.0f, 165.0f, 65.0f}, {290.0f, 165.0f, 114.0f}, {290.0f, 0.0f, 114.0f}}},
    {{{82.0f, 0.0f, 225.0f}, {82.0f, 165.0f, 225.0f}, {130.0f, 165.0f, 65.0f}, {130.0f, 0.0f, 65.0f}}},
    {{{240.0f, 0.0f, 272.0f}, {240.0f, 165.0f, 272.0f}, {82.0f, 165.0f, 225.0f}, {82.0f, 0.0f, 225.0f}}},
}};
const std::array<Quad, 5> kTallBlock{{
    {{{423.0f, 330.0f, 247.0f}, {265.0f, 330.0f, 296.0f}, {314.0f, 330.0f, 456.0f}, {472.0f, 330.0f, 406.0f}}},
    {{{423.0f, 0.0f, 247.0f}, {423.0f, 330.0f, 247.0f}, {472.0f, 330.0f, 406.0f}, {472.0f, 0.0f, 406.0f}}},
    {{{472.0f, 0.0f, 406.0f}, {472.0f, 330.0f, 406.0f}, {314.0f, 330.0f, 456.0f}, {314.0f, 0.0f, 456.0f}}},
    {{{314.0f, 0.0f, 456.0f}, {314.0f, 330.0f, 456.0f}, {265.0f, 330.0f, 296.0f}, {265.0f, 0.0f, 296.0f}}},
    {{{265.0f, 0.0f, 296.0f}, {265.0f, 330.0f, 296.0f}, {423.0f, 330.0f, 247.0f}, {423.0f, 0.0f, 247.0f}}},
}};

// Appends a flat-shaded triangle whose normal points towards `towards` side: `inward`
// = the normal faces `reference` (room surfaces face the room's centre), otherwise away
// from it (block faces). The winding is made counter-clockwise seen from the normal's side,
// as glTF's front faces, so back-face culling removes the walls' outsides.
void add_triangle(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 reference, bool inward) {
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const float side = glm::dot(reference - a, n);
    if ((side > 0.0f) != inward) {
        std::swap(b, c);
        n = -n;
    }
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (const glm::vec3& p : {a, b, c}) {
        mesh.positions.push_back(p * 0.001f);
        mesh.normals.push_back(n);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
}

void add_quad(Mesh& mesh, const Quad& q, glm::vec3 reference, bool inward) {
    add_triangle(mesh, q[0], q[1], q[2], reference, inward);
    add_triangle(mesh, q[0], q[2], q[3], reference, inward);
}

glm::vec3 centroid(const std::array<Quad, 5>& faces) {
    glm::vec3 sum(0.0f);
    for (const auto& q : faces)
        for (const auto& p : q) sum += p;
    return sum / 20.0f;
}

}  // namespace

Scene make_cornell_box() {
    Scene scene;
    scene.source = "cornell";
    // Linear RGB reflectances of the box's measured spectra (as in Mitsuba's cbox scene).
    // Rough dielectrics (Material's defaults): the diffuse box of the measurements.
    auto material = [](const char* name, glm::vec3 reflectance, glm::vec3 emissive) {
        Material m;
        m.name = name;
        m.base_color = glm::vec4(reflectance, 1.0f);
        m.emissive = emissive;
        return m;
    };
    scene.materials = {
        material("white", {0.725f, 0.71f, 0.68f}, glm::vec3(0.0f)),
        material("red", {0.63f, 0.065f, 0.05f}, glm::vec3(0.0f)),
        material("green", {0.14f, 0.45f, 0.091f}, glm::vec3(0.0f)),
        material("light", {0.78f, 0.78f, 0.78f}, {17.0f, 12.0f, 4.0f}),
    };
    const glm::vec3 room_centre(278.0f, 274.4f, 279.6f);
    auto add_mesh = [&](const char* name, int material) -> Mesh& {
        scene.meshes.push_back(Mesh{});
        scene.meshes.back().name = name;
        scene.meshes.back().material = material;
        return scene.meshes.back();
    };
    add_quad(add_mesh("floor", 0), kFloor, room_centre, true);
    add_quad(add_mesh("ceiling", 0), kCeiling, room_centre, true);
    add_quad(add_mesh("back_wall", 0), kBackWall, room_centre, true);
    add_quad(add_mesh("right_wall", 2), kRightWall, room_centre, true);
    add_quad(add_mesh("left_wall", 1), kLeftWall, room_centre, true);
    // The light faces down: its reference point lies below it.
    add_quad(add_mesh("light", 3), kLight, glm::vec3(278.0f, 0.0f, 279.5f), true);
    Mesh& short_block = add_mesh("short_block", 0);
    for (const auto& q : kShortBlock) add_quad(short_block, q, centroid(kShortBlock), false);
    Mesh& tall_block = add_mesh("tall_block", 0);
    for (const auto& q : kTallBlock) add_quad(tall_block, q, centroid(kTallBlock), false);

    for (int i = 0; i < static_cast<int>(scene.meshes.size()); ++i)
        scene.instances.push_back({i, glm::dmat4(1.0), scene.meshes[static_cast<std::size_t>(i)].name});

    // Camera from the data page: at (278, 273, -800) mm looking along +z, focal length
    // 35 mm on a 25 mm film: vertical field of view 2 atan(12.5 / 35) = 39.3077 degrees.
    Camera cam;
    cam.name = "cornell";
    cam.yfov = 2.0f * std::atan(0.0125f / 0.035f);
    cam.znear = 0.1f;
    cam.zfar = 10.0f;
    const glm::dvec3 eye(0.278, 0.273, -0.8);
    cam.world = glm::inverse(glm::lookAt(eye, eye + glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(0.0, 1.0, 0.0)));
    scene.cameras.push_back(cam);

    // A point light just below the light quad's centre. 683 cd = 1 W/sr (see kWattsPerLumen).
    Light light;
    light.type = Light::Type::Point;
    light.name = "ceiling_light";
    light.color = glm::vec3(1.0f, 0.85f, 0.65f);
    light.intensity = 80.0f;
    light.position = glm::vec3(0.278f, 0.54f, 0.2795f);
    scene.lights.push_back(light);
    return scene;
}

}  // namespace tessera
