#include "scene/gltf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "scene/gltf_accessor.hpp"
#include "scene/gltf_document.hpp"
#include "scene/gltf_images.hpp"
#include "scene/mip_chain.hpp"
#include "scene/tangents.hpp"

namespace tessera {
namespace {

using gltf::AccessorContext;

// KHR_texture_transform: uv' = T * R * S * (u, v, 1), baked into a mesh's TEXCOORD_0 at load
// (a primitive has one material, so the bake is exact). Identity when the extension is absent.
struct UvTransform {
    glm::mat3 m{1.0f};
    bool identity = true;
};

struct Loader {
    const tinygltf::Model& model;
    const gltf::Document& doc;
    std::string file, base_dir;
    Scene scene;
    // Per glTF texture: its Scene::textures index decoded from sRGB (base colour, emissive) and
    // as linear data (occlusion), -1 if left out; -2 not decoded yet.
    std::vector<int> texture_index, linear_index;
    std::vector<UvTransform> material_uv; // per glTF material
    std::vector<int> mesh_base;     // first Scene::meshes index of each glTF mesh's primitives
    std::vector<int> mesh_count;    // number of Scene meshes made from each glTF mesh

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw InputError(file + ": " + path + ": " + what);
    }
    AccessorContext ctx() const { return {model, file, &doc.absent_buffers}; }
    // The scene texture for a material's texture slot, decoded in the slot's colour space.
    template <class Info>
    int texture_of(const Info& t, const std::string& path, bool srgb = true);
    int decode_texture(std::size_t t, bool srgb);
    UvTransform uv_transform(const tinygltf::TextureInfo& t, const std::string& path) const;

    int default_material_index = -1;
    // glTF 2.0, 3.9.6: a primitive without a material gets every property's default, which
    // makes it a white rough metal (not the built-in scenes' rough dielectric).
    int default_material() {
        if (default_material_index < 0) {
            Material m;
            m.name = "default (glTF 2.0, 3.9.6)";
            m.metallic = 1.0f;
            scene.materials.push_back(m);
            material_uv.push_back({});
            default_material_index = static_cast<int>(scene.materials.size()) - 1;
        }
        return default_material_index;
    }

    void load_textures();
    void load_materials();
    void load_meshes();
    void add_primitive(int mesh_index, int prim_index);
    void visit(int node_index, const glm::dmat4& parent, std::vector<char>& on_path, int depth);
};

Wrap to_wrap(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
        default: return Wrap::Repeat;
    }
}

// glTF's magFilter and minFilter (the OpenGL enums, glTF 2.0 3.8.4.3). A minFilter names the
// filter within a level and, after _MIPMAP_, the one between levels. Undefined: trilinear,
// the "auto filtering" the spec leaves to the renderer.
Sampler to_sampler(const tinygltf::Sampler& s) {
    Sampler out;
    out.wrap_s = to_wrap(s.wrapS);
    out.wrap_t = to_wrap(s.wrapT);
    out.mag_filter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::Nearest : Filter::Linear;
    switch (s.minFilter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST: out.min_filter = Filter::Nearest, out.mipmap = MipmapMode::None; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR: out.min_filter = Filter::Linear, out.mipmap = MipmapMode::None; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: out.min_filter = Filter::Nearest, out.mipmap = MipmapMode::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: out.min_filter = Filter::Linear, out.mipmap = MipmapMode::Nearest; break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: out.min_filter = Filter::Nearest, out.mipmap = MipmapMode::Linear; break;
        default: out.min_filter = Filter::Linear, out.mipmap = MipmapMode::Linear; break;
    }
    return out;
}

// Extensions that give a texture another image in place of (or as well as) `source`, tried
// first when present; `source` is then the fallback (EXT_texture_webp, KHR_texture_basisu).
constexpr const char* kImageExtensions[] = {"EXT_texture_webp", "KHR_texture_basisu", "MSFT_texture_dds"};

// glTF texture t decoded into a scene texture: from sRGB where the slot holds colour (base
// colour, emissive: glTF 2.0, 3.9.2 and 3.9.3), as linear data elsewhere (occlusion, 3.9.4).
// Returns its index, or -1 (with one warning) when no image of it can be decoded.
int Loader::decode_texture(std::size_t t, bool srgb) {
    const gltf::ImageSources images{doc.images, model, file, base_dir};
    const auto& tex = model.textures[t];
    const std::string path = "textures[" + std::to_string(t) + "]";
    std::vector<std::pair<int, std::string>> candidates;  // image index, where it came from
    for (const char* ext : kImageExtensions)
        if (auto it = tex.extensions.find(ext); it != tex.extensions.end() && it->second.Has("source"))
            candidates.emplace_back(it->second.Get("source").GetNumberAsInt(), path + ".extensions." + ext + ".source");
    if (tex.source >= 0) candidates.emplace_back(tex.source, path + ".source");
    Texture out;
    out.name = tex.name;
    std::string why;
    bool decoded = false;
    for (const auto& [image, from] : candidates) {
        std::string reason;
        if (gltf::decode_image(images, image, srgb, out, reason)) {
            decoded = true;
            break;
        }
        why += (why.empty() ? "" : "; ") + from + " = images[" + std::to_string(image) + "]: " + reason;
    }
    if (!decoded) {
        if (candidates.empty()) why = "it has no source (valid glTF: an extension may supply the image)";
        warn(file + ": " + path + ": no image Tessera can decode (" + why +
             "); the texture is left out and its materials use their factors alone");
        return -1;
    }
    if (tex.sampler >= 0) {
        if (tex.sampler >= static_cast<int>(model.samplers.size()))
            fail(path + ".sampler", "index " + std::to_string(tex.sampler) + " is out of range");
        out.sampler = to_sampler(model.samplers[static_cast<std::size_t>(tex.sampler)]);
    }
    // Every texture gets its chain, whatever its sampler says, so that --texture-filter
    // can ask any texture for trilinear filtering.
    build_mip_chain(out);
    scene.textures.push_back(std::move(out));
    return static_cast<int>(scene.textures.size()) - 1;
}

void Loader::load_textures() {
    for (std::size_t t = 0; t < model.textures.size(); ++t) texture_index.push_back(decode_texture(t, true));
    linear_index.assign(model.textures.size(), -2);
}

template <class Info>
int Loader::texture_of(const Info& t, const std::string& path, bool srgb) {
    if (t.index < 0) return -1;
    if (t.index >= static_cast<int>(texture_index.size()))
        fail(path + ".index", "texture " + std::to_string(t.index) + " is out of range");
    const auto tc = t.extensions.find("KHR_texture_transform");
    const int set = tc != t.extensions.end() && tc->second.Has("texCoord") ? tc->second.Get("texCoord").GetNumberAsInt() : t.texCoord;
    if (set != 0)
        warn(file + ": " + path + ".texCoord: only TEXCOORD_0 is supported; TEXCOORD_0 is used");
    const auto i = static_cast<std::size_t>(t.index);
    if (srgb || texture_index[i] < 0) return texture_index[i];  // what cannot be decoded once is not tried twice
    if (linear_index[i] == -2) linear_index[i] = decode_texture(i, false);
    return linear_index[i];
}

UvTransform Loader::uv_transform(const tinygltf::TextureInfo& t, const std::string& path) const {
    UvTransform out;
    const auto it = t.extensions.find("KHR_texture_transform");
    if (t.index < 0 || it == t.extensions.end()) return out;
    const tinygltf::Value& v = it->second;
    auto vec2 = [&](const char* key, glm::vec2 fallback) {
        if (!v.Has(key)) return fallback;
        const tinygltf::Value& a = v.Get(key);
        if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
            fail(path + ".extensions.KHR_texture_transform." + key, "must be an array of 2 numbers");
        return glm::vec2(static_cast<float>(a.Get(0).GetNumberAsDouble()), static_cast<float>(a.Get(1).GetNumberAsDouble()));
    };
    const glm::vec2 offset = vec2("offset", glm::vec2(0.0f)), scale = vec2("scale", glm::vec2(1.0f));
    const float r = v.Has("rotation") ? static_cast<float>(v.Get("rotation").GetNumberAsDouble()) : 0.0f;
    // The extension's matrices, column-major: translation * rotation * scale.
    const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 rotation(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
    const glm::mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    out.m = translation * rotation * scaling;
    out.identity = out.m == glm::mat3(1.0f);
    return out;
}

void Loader::load_materials() {
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const auto& m = model.materials[i];
        const std::string path = "materials[" + std::to_string(i) + "]";
        Material out;
        out.name = m.name;
        const auto& f = m.pbrMetallicRoughness.baseColorFactor;
        if (f.size() == 4) out.base_color = glm::vec4(f[0], f[1], f[2], f[3]);
        const std::string base_path = path + ".pbrMetallicRoughness.baseColorTexture";
        out.base_color_texture = texture_of(m.pbrMetallicRoughness.baseColorTexture, base_path);
        out.emissive_texture = texture_of(m.emissiveTexture, path + ".emissiveTexture");
        if (m.emissiveFactor.size() == 3)
            out.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
        if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end() && it->second.Has("emissiveStrength")) {
            const double k = it->second.Get("emissiveStrength").GetNumberAsDouble();
            if (!(k >= 0.0) || !std::isfinite(k))
                fail(path + ".extensions.KHR_materials_emissive_strength.emissiveStrength", "must be a finite number >= 0");
            out.emissive *= static_cast<float>(k);
        }
        out.double_sided = m.doubleSided;
        // glTF 2.0, 3.9.2: metallic and roughness default to 1, a rough metal.
        out.metallic = static_cast<float>(m.pbrMetallicRoughness.metallicFactor);
        out.roughness = static_cast<float>(m.pbrMetallicRoughness.roughnessFactor);
        if (!(out.metallic >= 0.0f && out.metallic <= 1.0f)) fail(path + ".pbrMetallicRoughness.metallicFactor", "must be in [0, 1]");
        if (!(out.roughness >= 0.0f && out.roughness <= 1.0f)) fail(path + ".pbrMetallicRoughness.roughnessFactor", "must be in [0, 1]");
        out.metallic_roughness_texture =
            texture_of(m.pbrMetallicRoughness.metallicRoughnessTexture, path + ".pbrMetallicRoughness.metallicRoughnessTexture", false);
        // 3.9.3: tangent-space normals, linear; scale multiplies X and Y.
        out.normal_texture = texture_of(m.normalTexture, path + ".normalTexture", false);
        out.normal_scale = static_cast<float>(m.normalTexture.scale);
        if (!std::isfinite(out.normal_scale)) fail(path + ".normalTexture.scale", "must be a finite number");
        // 3.9.4, "Alpha Coverage".
        if (m.alphaMode == "MASK") out.alpha_mode = AlphaMode::Mask;
        else if (m.alphaMode == "BLEND") out.alpha_mode = AlphaMode::Blend;
        else if (!m.alphaMode.empty() && m.alphaMode != "OPAQUE") fail(path + ".alphaMode", "must be OPAQUE, MASK or BLEND, not '" + m.alphaMode + "'");
        out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
        if (!(out.alpha_cutoff >= 0.0f) || !std::isfinite(out.alpha_cutoff)) fail(path + ".alphaCutoff", "must be a finite number >= 0");
        // glTF 2.0, 3.9.4: occlusion is the red channel, linear, scaled toward 1 by strength.
        out.occlusion_texture = texture_of(m.occlusionTexture, path + ".occlusionTexture", false);
        out.occlusion_strength = static_cast<float>(m.occlusionTexture.strength);
        if (!(out.occlusion_strength >= 0.0f && out.occlusion_strength <= 1.0f))
            fail(path + ".occlusionTexture.strength", "must be in [0, 1]");
        // One transform per mesh's uv0: the base colour's, else the emissive texture's.
        const UvTransform base_uv = uv_transform(m.pbrMetallicRoughness.baseColorTexture, base_path);
        const UvTransform emissive_uv = uv_transform(m.emissiveTexture, path + ".emissiveTexture");
        UvTransform uv = base_uv.identity && m.pbrMetallicRoughness.baseColorTexture.index < 0 ? emissive_uv : base_uv;
        if (out.base_color_texture >= 0 && out.emissive_texture >= 0 && base_uv.m != emissive_uv.m)
            warn(file + ": " + path + ".emissiveTexture.extensions.KHR_texture_transform: differs from the base colour's; "
                 "both textures use the base colour's transform");
        // KHR_materials_unlit: the base colour is the result, unlit. Drawn as emission of the
        // base colour with a black albedo, so lights, the ambient term and AO (with the default
        // --ao-apply ambient) leave it unchanged.
        if (m.extensions.count("KHR_materials_unlit")) {
            out.emissive = glm::vec3(out.base_color);
            out.emissive_texture = out.base_color_texture;
            out.base_color = glm::vec4(0.0f, 0.0f, 0.0f, out.base_color.a);
            out.base_color_texture = -1;
            out.metallic = 0.0f, out.roughness = 1.0f, out.metallic_roughness_texture = -1;  // nothing is reflected
            uv = base_uv;
        }
        material_uv.push_back(uv);
        scene.materials.push_back(out);
    }
}

// Flat normals for a primitive without NORMAL: the triangles are unwelded so each corner can
// carry its face's normal (glTF 2.0 spec 3.7.2.1: "client implementations must calculate flat
// normals").
void make_flat(Mesh& mesh) {
    Mesh flat;
    flat.name = mesh.name;
    flat.material = mesh.material;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[i]], b = mesh.positions[mesh.indices[i + 1]],
                        c = mesh.positions[mesh.indices[i + 2]];
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[i + static_cast<std::size_t>(k)];
            flat.positions.push_back(mesh.positions[v]);
            flat.normals.push_back(n);
            if (!mesh.uv0.empty()) flat.uv0.push_back(mesh.uv0[v]);
            if (!mesh.colors0.empty()) flat.colors0.push_back(mesh.colors0[v]);
            flat.indices.push_back(static_cast<std::uint32_t>(flat.indices.size()));
        }
    }
    mesh = std::move(flat);
}

// Triangle lists from TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN (glTF 2.0 spec 3.7.2.1).
std::vector<std::uint32_t> to_triangle_list(const std::vector<std::uint32_t>& idx, int mode) {
    std::vector<std::uint32_t> out;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.assign(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(idx.size() / 3 * 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 2; i < idx.size(); ++i) {
            if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
            else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
        }
    } else {
        for (std::size_t i = 2; i < idx.size(); ++i) out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
    }
    return out;
}

void Loader::add_primitive(int mesh_index, int prim_index) {
    const auto& gmesh = model.meshes[static_cast<std::size_t>(mesh_index)];
    const auto& prim = gmesh.primitives[static_cast<std::size_t>(prim_index)];
    const std::string path =
        "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(prim_index) + "]";
    const std::string label = "mesh '" + gmesh.name + "' (" + path + ")";
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        warn(file + ": " + label + ": mode " + std::to_string(prim.mode) +
             " is not a triangle mode; the primitive is skipped");
        return;
    }
    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) {  // valid glTF (POSITION is optional); nothing to draw
        warn(file + ": " + label + ": has no POSITION; the primitive is skipped");
        return;
    }
    Mesh mesh;
    mesh.name = gmesh.name.empty() ? "mesh" + std::to_string(mesh_index) : gmesh.name;
    if (gmesh.primitives.size() > 1) mesh.name += "/" + std::to_string(prim_index);
    if (prim.material >= static_cast<int>(model.materials.size()))
        fail(path + ".material", "index " + std::to_string(prim.material) + " is out of range");
    mesh.material = prim.material >= 0 ? prim.material : default_material();

    const std::vector<float> pos = gltf::read_floats(ctx(), pos_it->second, 3);
    const std::size_t nverts = pos.size() / 3;
    for (std::size_t i = 0; i < nverts; ++i) mesh.positions.emplace_back(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
        const std::vector<float> n = gltf::read_floats(ctx(), it->second, 3);
        if (n.size() != pos.size()) fail(path + ".attributes.NORMAL", "count differs from POSITION's");
        for (std::size_t i = 0; i < nverts; ++i) mesh.normals.emplace_back(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
    }
    if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
        const std::vector<float> uv = gltf::read_floats(ctx(), it->second, 2);
        if (uv.size() / 2 != nverts) fail(path + ".attributes.TEXCOORD_0", "count differs from POSITION's");
        for (std::size_t i = 0; i < nverts; ++i) mesh.uv0.emplace_back(uv[2 * i], uv[2 * i + 1]);
        if (mesh.material >= 0 && !material_uv[static_cast<std::size_t>(mesh.material)].identity) {
            const glm::mat3& t = material_uv[static_cast<std::size_t>(mesh.material)].m;
            for (glm::vec2& p : mesh.uv0) p = glm::vec2(t * glm::vec3(p, 1.0f));
        }
    }
    // COLOR_0: a linear RGB or RGBA multiplier of the base colour (glTF 2.0, 3.7.2.1), float or
    // normalized unsigned integers.
    if (auto it = prim.attributes.find("COLOR_0"); it != prim.attributes.end()) {
        const int a = it->second;
        if (a < 0 || a >= static_cast<int>(model.accessors.size())) fail(path + ".attributes.COLOR_0", "accessor index out of range");
        const int type = model.accessors[static_cast<std::size_t>(a)].type;
        if (type != TINYGLTF_TYPE_VEC3 && type != TINYGLTF_TYPE_VEC4) fail(path + ".attributes.COLOR_0", "must be VEC3 or VEC4");
        const int n = type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
        const std::vector<float> c = gltf::read_floats(ctx(), a, n);
        if (c.size() / static_cast<std::size_t>(n) != nverts) fail(path + ".attributes.COLOR_0", "count differs from POSITION's");
        for (std::size_t i = 0; i < nverts; ++i)
            mesh.colors0.emplace_back(c[n * i], c[n * i + 1], c[n * i + 2], n == 4 ? c[n * i + 3] : 1.0f);
    }
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
        idx = gltf::read_indices(ctx(), prim.indices);
        for (std::size_t i = 0; i < idx.size(); ++i)
            if (idx[i] >= nverts)
                fail("accessors[" + std::to_string(prim.indices) + "]",
                     "index value " + std::to_string(idx[i]) + " at element " + std::to_string(i) +
                         " is past the vertex count " + std::to_string(nverts) + " of " + path);
    } else {
        idx.resize(nverts);
        for (std::size_t i = 0; i < nverts; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    mesh.indices = to_triangle_list(idx, prim.mode);
    if (auto it = prim.attributes.find("TANGENT"); it != prim.attributes.end() && !mesh.normals.empty()) {
        const std::vector<float> t = gltf::read_floats(ctx(), it->second, 4);
        if (t.size() / 4 != nverts) fail(path + ".attributes.TANGENT", "count differs from POSITION's");
        for (std::size_t i = 0; i < nverts; ++i)  // w is +1 or -1; anything else is read by its sign
            mesh.tangents.emplace_back(t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3] < 0.0f ? -1.0f : 1.0f);
    }
    // 3.7.2.1: without NORMAL, flat normals, and the file's tangents (if any) are ignored.
    if (mesh.normals.empty()) make_flat(mesh);
    // Tangents only where a normal map needs them: the file's, else MikkTSpace's rules.
    const bool normal_mapped = scene.material_of(mesh).normal_texture >= 0 && !mesh.uv0.empty();
    if (!normal_mapped) mesh.tangents.clear();
    else if (mesh.tangents.empty()) generate_tangents(mesh);
    scene.meshes.push_back(std::move(mesh));
}

void Loader::load_meshes() {
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        mesh_base.push_back(static_cast<int>(scene.meshes.size()));
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
            add_primitive(static_cast<int>(m), static_cast<int>(p));
        mesh_count.push_back(static_cast<int>(scene.meshes.size()) - mesh_base.back());
    }
}

// A node's local transform, in double from the JSON's doubles (see MeshInstance::world).
glm::dmat4 local_transform(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = n.matrix[static_cast<std::size_t>(i)];
        return m;  // glTF matrices are column-major, as GLM's
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (n.translation.size() == 3)
        t = glm::translate(glm::dmat4(1.0), glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)  // glTF stores (x, y, z, w); glm::dquat takes (w, x, y, z)
        r = glm::mat4_cast(glm::normalize(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
    if (n.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return t * r * s;
}

// A camera's world matrix without scale: the view must be a rigid transform.
glm::dmat4 rigid(const glm::dmat4& m) {
    glm::dmat4 out = m;
    for (int c = 0; c < 3; ++c) {
        const double len = glm::length(glm::dvec3(m[c]));
        if (len > 0.0) out[c] = m[c] / len;
    }
    return out;
}

void Loader::visit(int node_index, const glm::dmat4& parent, std::vector<char>& on_path, int depth) {
    const std::string path = "nodes[" + std::to_string(node_index) + "]";
    if (node_index < 0 || node_index >= static_cast<int>(model.nodes.size()))
        fail(path, "node index is out of range (the file has " + std::to_string(model.nodes.size()) + " nodes)");
    if (on_path[static_cast<std::size_t>(node_index)]) fail(path + ".children", "the node graph has a cycle");
    if (depth > 1024) fail(path, "node hierarchy deeper than 1024 levels");
    on_path[static_cast<std::size_t>(node_index)] = 1;
    const auto& n = model.nodes[static_cast<std::size_t>(node_index)];
    const glm::dmat4 world = parent * local_transform(n);
    // Composed in double, drawn in float: a value past float's range is as unusable as a NaN.
    for (int i = 0; i < 16; ++i)
        if (!(std::fabs(glm::value_ptr(world)[i]) <= std::numeric_limits<float>::max()))
            fail(path, "transform has a NaN or infinite value (in float, which the vertices are drawn in)");
    if (n.mesh >= 0) {
        if (n.mesh >= static_cast<int>(model.meshes.size())) fail(path + ".mesh", "index is out of range");
        for (int k = 0; k < mesh_count[static_cast<std::size_t>(n.mesh)]; ++k)
            scene.instances.push_back({mesh_base[static_cast<std::size_t>(n.mesh)] + k, world, n.name});
    }
    if (n.camera >= 0) {
        if (n.camera >= static_cast<int>(model.cameras.size())) fail(path + ".camera", "index is out of range");
        const auto& c = model.cameras[static_cast<std::size_t>(n.camera)];
        Camera cam;
        cam.name = c.name.empty() ? n.name : c.name;
        cam.world = rigid(world);
        const std::string cpath = "cameras[" + std::to_string(n.camera) + "]";
        if (c.type == "orthographic") {
            cam.type = Camera::Type::Orthographic;
            cam.xmag = static_cast<float>(c.orthographic.xmag);
            cam.ymag = static_cast<float>(c.orthographic.ymag);
            cam.znear = static_cast<float>(c.orthographic.znear);
            cam.zfar = static_cast<float>(c.orthographic.zfar);
            if (!(cam.xmag != 0.0f) || !(cam.ymag != 0.0f)) fail(cpath + ".orthographic", "xmag and ymag must be non-zero");
            if (!(cam.zfar > cam.znear) || cam.znear < 0.0f) fail(cpath + ".orthographic.zfar", "must be > znear >= 0");
        } else {
            cam.yfov = static_cast<float>(c.perspective.yfov);
            cam.znear = static_cast<float>(c.perspective.znear);
            if (c.perspective.zfar > 0.0) cam.zfar = static_cast<float>(c.perspective.zfar);
            if (c.perspective.aspectRatio > 0.0) cam.aspect = static_cast<float>(c.perspective.aspectRatio);
            if (!(cam.yfov > 0.0f) || !(cam.yfov < 3.14159f)) fail(cpath + ".perspective.yfov", "must be in (0, pi)");
            if (!(cam.znear > 0.0f)) fail(cpath + ".perspective.znear", "must be > 0");
            if (!(cam.zfar > cam.znear)) fail(cpath + ".perspective.zfar", "must be > znear");
        }
        scene.cameras.push_back(cam);
    }
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light")) {
        const int li = it->second.Get("light").GetNumberAsInt();
        if (li < 0 || li >= static_cast<int>(model.lights.size()))
            fail(path + ".extensions.KHR_lights_punctual.light", "index is out of range");
        const auto& l = model.lights[static_cast<std::size_t>(li)];
        Light light;
        light.name = l.name;
        if (l.color.size() == 3) light.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
        light.intensity = static_cast<float>(l.intensity);
        light.range = static_cast<float>(l.range);
        light.inner_cone = static_cast<float>(l.spot.innerConeAngle);
        light.outer_cone = static_cast<float>(l.spot.outerConeAngle);
        light.type = l.type == "directional" ? Light::Type::Directional
                     : l.type == "spot"      ? Light::Type::Spot
                                             : Light::Type::Point;
        light.position = glm::dvec3(world[3]);
        // KHR_lights_punctual: lights shine down their local -Z.
        light.direction = glm::vec3(glm::normalize(glm::dvec3(world * glm::dvec4(0.0, 0.0, -1.0, 0.0))));
        scene.lights.push_back(light);
    }
    for (int child : n.children) visit(child, world, on_path, depth + 1);
    on_path[static_cast<std::size_t>(node_index)] = 0;
}

// tinygltf's messages quote data URIs whole: a megabyte of base64 in one error line. Any
// run of over 64 non-blank characters keeps its first 40 and says how long it was.
std::string readable_tinygltf_message(const std::string& err) {
    std::string out;
    for (std::size_t i = 0; i < err.size() && out.size() < 2000;) {
        std::size_t end = i;
        while (end < err.size() && !std::isspace(static_cast<unsigned char>(err[end]))) ++end;
        const std::size_t n = end - i;
        out += n > 64 ? err.substr(i, 40) + "... (" + std::to_string(n) + " characters)" : err.substr(i, n);
        if (end < err.size()) out += err[end] == '\n' ? ' ' : err[end];
        i = end + 1;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace

Scene load_gltf(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path + ": no such file");
    const auto size = fs::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot read: " + ec.message());
    if (size > kMaxGltfFileBytes)
        throw InputError(path + ": " + std::to_string(size) + " bytes is larger than the " +
                         std::to_string(kMaxGltfFileBytes >> 20) + " MiB limit");
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        throw InputError(path + ": cannot read");
    const std::string base_dir = fs::path(path).parent_path().string();
    return load_gltf_memory(bytes.data(), bytes.size(), path, base_dir.empty() ? "." : base_dir);
}

// The extensions Tessera implements; a file may require these and no others.
constexpr const char* kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit",
    "KHR_mesh_quantization", "KHR_texture_transform",      "EXT_texture_webp"};

bool supported(const std::string& e) {
    for (const char* s : kSupportedExtensions)
        if (e == s) return true;
    return false;
}

Scene load_gltf_memory(const unsigned char* data, std::size_t size, const std::string& path, const std::string& base_dir) {
    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    std::string err, warning;
    if (size > kMaxGltfFileBytes) throw InputError(path + ": larger than the file size limit");
    const gltf::Document doc = gltf::prepare(data, size, path, base_dir);
    // GLB by its magic number (glTF 2.0 spec 4.4.1), whatever the file is called.
    const bool binary = doc.bytes.size() >= 4 && std::memcmp(doc.bytes.data(), "glTF", 4) == 0;
    const bool ok = binary ? gltf.LoadBinaryFromMemory(&model, &err, &warning, doc.bytes.data(),
                                                       static_cast<unsigned int>(doc.bytes.size()), base_dir)
                           : gltf.LoadASCIIFromString(&model, &err, &warning, reinterpret_cast<const char*>(doc.bytes.data()),
                                                      static_cast<unsigned int>(doc.bytes.size()), base_dir);
    if (!warning.empty()) warn(path + ": " + readable_tinygltf_message(warning));
    if (!ok)
        throw InputError(path + ": cannot load glTF: " + (err.empty() ? std::string("unknown error") : readable_tinygltf_message(err)));
    for (std::size_t i = 0; i < model.extensionsRequired.size(); ++i)
        if (!supported(model.extensionsRequired[i]))
            throw InputError(path + ": extensionsRequired[" + std::to_string(i) + "]: '" + model.extensionsRequired[i] +
                             "' is not supported, and the file cannot be drawn without it");
    for (std::size_t i = 0; i < model.extensionsUsed.size(); ++i)
        if (!supported(model.extensionsUsed[i]) &&
            std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), model.extensionsUsed[i]) ==
                model.extensionsRequired.end())
            warn(path + ": extensionsUsed[" + std::to_string(i) + "]: '" + model.extensionsUsed[i] +
                 "' is not supported; it is ignored and what the file gives without it is drawn");

    Loader loader{model, doc, path, base_dir, {}, {}, {}, {}, {}, {}};
    loader.scene.source = path;
    loader.load_textures();
    loader.load_materials();
    loader.load_meshes();
    std::vector<char> on_path(model.nodes.size(), 0);
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (s >= static_cast<int>(model.scenes.size())) throw InputError(path + ": scene: index is out of range");
        roots = model.scenes[static_cast<std::size_t>(s)].nodes;
    } else {
        // No scenes: every node that is nobody's child is a root.
        std::vector<char> is_child(model.nodes.size(), 0);
        for (const auto& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && c < static_cast<int>(model.nodes.size())) is_child[static_cast<std::size_t>(c)] = 1;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    for (int r : roots) loader.visit(r, glm::dmat4(1.0), on_path, 0);
    return std::move(loader.scene);
}

}  // namespace tessera
