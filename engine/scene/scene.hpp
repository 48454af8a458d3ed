#pragma once
// The scene model every front end (glTF loader, built-in scenes) produces and every pass
// consumes. Units are metres; world space is glTF's: right-handed, +Y up.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/ext/matrix_double4x4.hpp>
#include <glm/ext/vector_double3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tessera {

// A triangle list. Normals are always present (the loader computes flat normals when a
// file has none); uv0 is empty when the mesh has no TEXCOORD_0, colors0 when it has no COLOR_0.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uv0;
    std::vector<glm::vec4> colors0;      // COLOR_0, linear RGBA; empty when the mesh has none
    std::vector<std::uint32_t> indices;  // 3 per triangle
    int material = -1;                   // -1: the default material
};

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter { Nearest, Linear };
// Between mip levels (the _MIPMAP_ part of a glTF minFilter): none (level 0 only), the nearest
// level, or a blend of the two nearest levels (trilinear with Filter::Linear).
enum class MipmapMode { None, Nearest, Linear };

// How a texture is read (glTF 2.0, 3.8.4.3 "Samplers"). A sampler with no minFilter lets the
// renderer choose ("auto filtering"): LINEAR_MIPMAP_LINEAR, trilinear.
struct Sampler {
    Wrap wrap_s = Wrap::Repeat;
    Wrap wrap_t = Wrap::Repeat;
    Filter mag_filter = Filter::Linear;
    Filter min_filter = Filter::Linear;
    MipmapMode mipmap = MipmapMode::Linear;
    // Probes along the footprint's major axis, at most (EXT_texture_filter_anisotropic's
    // maxAnisotropy). glTF has no field for it: it is the render's --anisotropy.
    int max_anisotropy = 1;
};

// One level of a texture's mip chain: level k is max(1, floor(size / 2^k)) texels on a side
// (OpenGL 4.6, 8.14.3), linear RGBA, row 0 = the image's first (top) row.
struct TextureLevel {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;
};

struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;  // level 0, the image: linear RGBA, row 0 = the image's first (top) row
    std::vector<TextureLevel> mips; // levels 1, 2, ... down to 1x1 (scene/mip_chain.hpp), built at load
    Sampler sampler;

    int levels() const { return 1 + static_cast<int>(mips.size()); }
};

struct Material {
    std::string name;
    glm::vec4 base_color{1.0f};     // linear
    int base_color_texture = -1;    // index into Scene::textures
    glm::vec3 emissive{0.0f};       // linear radiance added by the lighting pass
    int emissive_texture = -1;      // multiplies `emissive` (sRGB-encoded, glTF 3.9.3)
    // Baked ambient occlusion (glTF 3.9.4): its red channel, linear, as 1 + strength (R - 1).
    // It and SSAO combine by their minimum (docs/pipeline.md, "Lighting").
    int occlusion_texture = -1;
    float occlusion_strength = 1.0f;
    bool double_sided = false;
};

// One draw: a mesh placed in the world. glTF nodes that share a mesh give several instances.
// Placements are kept in double, as the file's JSON numbers are: a float matrix rounds a
// translation of 1e5 m to 8 mm steps, and that error survives the camera-relative
// model-view (docs/numerics.md, case 8). Vertices stay float, in the mesh's own frame.
struct MeshInstance {
    int mesh = 0;
    glm::dmat4 world{1.0};
    std::string node_name;
    // A negative determinant (an odd number of mirror axes) turns the winding of every
    // triangle around: glTF 2.0, 3.7.4 makes clockwise the front then.
    bool mirrored() const;
};

struct Camera {
    enum class Type { Perspective, Orthographic };
    Type type = Type::Perspective;
    std::string name;
    glm::dmat4 world{1.0};  // camera-to-world, in double like MeshInstance::world; looks down its local -Z
    float yfov = 0.785398f; // radians (perspective)
    float xmag = 1.0f, ymag = 1.0f;  // half extents (orthographic)
    float znear = 0.1f;
    float zfar = std::numeric_limits<float>::infinity();  // infinite far plane if not given
    std::optional<float> aspect;  // the file's aspectRatio; the render's W/H is used instead

    glm::dmat4 view() const;  // world-to-camera, in double: see MeshInstance::world
    // Standard: OpenGL-style clip space (z in [-w, w]) as glTF's projection matrices define it.
    // Reversed: z in [0, w] with the near plane at z = w and the far plane (or infinity) at
    // z = 0, for a float depth buffer (Reed 2015, "Depth Precision Visualized").
    glm::mat4 projection(float render_aspect, bool reversed_depth = false) const;
};

// KHR_lights_punctual. `intensity` keeps the file's units (candela for point and spot lights,
// lux for directional ones); lighting converts with kWattsPerLumen, see docs/pipeline.md.
struct Light {
    enum class Type { Point, Spot, Directional };
    Type type = Type::Point;
    std::string name;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  // 0 = infinite
    float inner_cone = 0.0f;
    float outer_cone = 0.785398f;
    glm::dvec3 position{0.0};               // world, in double like MeshInstance::world
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world, the direction the light shines
};

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};
    bool empty() const { return min.x > max.x; }
};

struct Scene {
    std::string source;  // file path or built-in name, for messages
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<MeshInstance> instances;
    std::vector<Camera> cameras;  // in traversal order
    std::vector<Light> lights;

    Bounds world_bounds() const;
    bool uses_textures() const;
    bool uses_emission() const;
    bool uses_vertex_colors() const;   // a drawn mesh has COLOR_0
    bool uses_occlusion() const;       // a drawn mesh's material has an occlusion texture (and the mesh UVs)
    const Material& material_of(const Mesh& mesh) const;
};

// A camera that frames `bounds` when a scene has none: looking down -Z from the +Z side
// of the bounding sphere, 45 degree vertical field of view, near and far planes that
// enclose the sphere (docs/pipeline.md, "Default camera").
Camera default_camera(const Bounds& bounds);

}  // namespace tessera
