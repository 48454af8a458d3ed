// The glTF loader: cameras, lights, transforms, accessor types, sparse, non-indexed, and
// clear errors for bad input.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gltf_builder.hpp"
#include "scene/gltf_loader.hpp"

namespace tessera {
namespace {

using nlohmann::json;
using test::GltfBuilder;

// Expects load_gltf to throw InputError whose message contains every fragment.
void expect_error(const std::string& path, std::initializer_list<std::string> fragments) {
    try {
        load_gltf(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
    }
}

TEST(GltfLoader, IndexedTriangleWithoutNormalsGetsFlatNormals) {
    GltfBuilder b;
    b.add_triangle_node();
    const Scene s = load_gltf(b.write("flat.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.instances.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.indices.size(), 3u);
    for (const auto& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(GltfLoader, NonIndexedStripAndFanBecomeTriangleLists) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}})}});                  // TRIANGLES: 1 tri (4th vertex left over)
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}, {"mode", 5}})}});     // STRIP: 2 tris
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}, {"mode", 6}})}});     // FAN: 2 tris
    const Scene s = load_gltf(b.write("modes.gltf"));
    ASSERT_EQ(s.meshes.size(), 3u);
    EXPECT_EQ(s.meshes[0].indices.size(), 3u);
    EXPECT_EQ(s.meshes[1].indices.size(), 6u);
    EXPECT_EQ(s.meshes[2].indices.size(), 6u);
    // Strip triangle 1 keeps the winding of triangle 0: (1, 0, 2) reversed to (2, 1, 3) order rules.
    const Mesh& strip = s.meshes[1];
    const glm::vec3 n0 = strip.normals[0], n1 = strip.normals[3];
    EXPECT_GT(glm::dot(n0, n1), 0.99f) << "strip triangles must face the same way";
}

TEST(GltfLoader, PointsAndLinesAreSkippedWithAWarning) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}, {"mode", 0}})}});
    b.add_triangle_node();
    testing::internal::CaptureStderr();
    const Scene s = load_gltf(b.write("points.gltf"));
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(s.meshes.size(), 1u);
    EXPECT_NE(err.find("meshes[0].primitives[0]"), std::string::npos) << err;
    EXPECT_NE(err.find("skipped"), std::string::npos) << err;
}

TEST(GltfLoader, ComponentTypesAndNormalization) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    // Normals as normalized BYTE: 127 -> 1, -128 -> -1 (clamped), 0 -> 0.
    const int n = b.accessor(std::vector<std::int8_t>{0, 0, 127, 0, 0, -128, 127, 0, 0, 0, 0, 0}, 5120, "VEC3", 3, true);
    // UVs as normalized UNSIGNED_SHORT and the same as UNSIGNED_BYTE in another primitive.
    const int uv16 = b.accessor(std::vector<std::uint16_t>{0, 65535, 32768, 0, 65535, 65535}, 5123, "VEC2", 3, true);
    const int uv8 = b.accessor(std::vector<std::uint8_t>{0, 255, 51, 0, 255, 255, 0, 0}, 5121, "VEC2", 3, true);
    const int idx8 = b.accessor(std::vector<std::uint8_t>{0, 1, 2, 0}, 5121, "SCALAR", 3);
    const int idx32 = b.accessor(std::vector<std::uint32_t>{2, 1, 0}, 5125, "SCALAR", 3);
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", uv16}}}, {"indices", idx8}})}});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv8}}}, {"indices", idx32}})}});
    const Scene s = load_gltf(b.write("types.gltf"));
    ASSERT_EQ(s.meshes.size(), 2u);
    const Mesh& a = s.meshes[0];
    EXPECT_EQ(a.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(a.normals[1], glm::vec3(0, 0, -1));
    EXPECT_EQ(a.normals[2], glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(a.uv0[0].y, 1.0f);
    EXPECT_NEAR(a.uv0[1].x, 32768.0f / 65535.0f, 1e-7f);
    const Mesh& c = s.meshes[1];
    EXPECT_EQ(c.uv0.size(), 3u) << "flat-normal meshes are unwelded to 3 vertices per triangle";
    EXPECT_EQ(c.indices.size(), 3u);
    // Unwelded order follows the UNSIGNED_INT indices 2, 1, 0: the first corner is vertex 2.
    EXPECT_FLOAT_EQ(c.uv0[0].x, 1.0f);
    EXPECT_FLOAT_EQ(c.uv0[1].x, 0.2f);
}

TEST(GltfLoader, ByteStrideInterleavedAttributes) {
    GltfBuilder b;
    // position xyz + 1 float padding, stride 16
    const std::vector<float> data{0, 0, 0, 9, 2, 0, 0, 9, 0, 3, 0, 9};
    const int v = b.view(data);
    b.doc["bufferViews"][v]["byteStride"] = 16;
    b.doc["accessors"].push_back({{"bufferView", v}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", 0}}}})}});
    const Scene s = load_gltf(b.write("stride.gltf"));
    EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(2, 0, 0));
    EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 3, 0));
}

TEST(GltfLoader, SparseAccessorWithAndWithoutBufferView) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int si = b.view(std::vector<std::uint16_t>{2, 0});
    const int sv = b.view(std::vector<float>{0, 5, 0});
    b.doc["accessors"][p]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", si}, {"componentType", 5123}}},
                                       {"values", {{"bufferView", sv}}}};
    // A sparse accessor with no bufferView: zeros, then the substitution.
    const int si2 = b.view(std::vector<std::uint8_t>{1, 2, 0, 0});
    const int sv2 = b.view(std::vector<float>{4, 0, 0, 0, 4, 0});
    b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                  {"sparse", {{"count", 2}, {"indices", {{"bufferView", si2}, {"componentType", 5121}}},
                                              {"values", {{"bufferView", sv2}}}}}});
    const int zero_based = static_cast<int>(b.doc["accessors"].size()) - 1;
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}})}});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", zero_based}}}})}});
    const Scene s = load_gltf(b.write("sparse.gltf"));
    EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0, 5, 0));
    EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(s.meshes[1].positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(s.meshes[1].positions[1], glm::vec3(4, 0, 0));
    EXPECT_EQ(s.meshes[1].positions[2], glm::vec3(0, 4, 0));
}

TEST(GltfLoader, NodeHierarchyTrsAndMatrixAndSharedMeshes) {
    GltfBuilder b;
    const int m = b.mesh({{"attributes", {{"POSITION", b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0})}}}});
    const int child = b.node({{"mesh", m}, {"translation", {1, 0, 0}}}, false);
    // Parent: rotate 90 degrees about +Z (quaternion x, y, z, w), scale 2.
    const float h = std::sqrt(0.5f);
    b.node({{"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}, {"children", {child}}});
    b.node({{"mesh", m}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 7, 1}}});
    const Scene s = load_gltf(b.write("hierarchy.gltf"));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.instances.size(), 2u);
    const glm::dvec4 o = s.instances[0].world * glm::dvec4(0, 0, 0, 1);
    EXPECT_NEAR(o.x, 0.0, 1e-6);
    EXPECT_NEAR(o.y, 2.0, 1e-6);  // (1,0,0) scaled by 2 then rotated onto +Y
    const glm::dvec4 q = s.instances[1].world * glm::dvec4(0, 0, 0, 1);
    EXPECT_DOUBLE_EQ(q.z, 7.0);
}

TEST(GltfLoader, CamerasInTraversalOrderPerspectiveAndOrthographic) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["cameras"] = json::array({{{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.5}, {"zfar", 20}}}},
                                    {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.01}}}}});
    b.node({{"camera", 1}, {"translation", {0, 0, 5}}});
    b.node({{"camera", 0}, {"translation", {0, 1, 0}}, {"scale", {3, 3, 3}}});
    const Scene s = load_gltf(b.write("cameras.gltf"));
    ASSERT_EQ(s.cameras.size(), 2u);
    EXPECT_EQ(s.cameras[0].type, Camera::Type::Perspective);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.5f);
    EXPECT_TRUE(std::isinf(s.cameras[0].zfar)) << "no zfar: infinite projection";
    EXPECT_EQ(s.cameras[1].type, Camera::Type::Orthographic);
    EXPECT_FLOAT_EQ(s.cameras[1].xmag, 2.0f);
    // The camera's scale is removed: the view stays rigid.
    const glm::dmat4 v = s.cameras[1].view();
    EXPECT_NEAR(glm::length(glm::dvec3(v[0])), 1.0, 1e-12);
    EXPECT_NEAR((v * glm::dvec4(0, 1, 0, 1)).y, 0.0, 1e-12);
}

TEST(GltfLoader, PunctualLightsPositionedAndAimedByTheirNodes) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"]["KHR_lights_punctual"]["lights"] =
        json::array({{{"type", "point"}, {"intensity", 50}, {"color", {1, 0.5, 0.25}}, {"range", 4}},
                     {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.3}}}},
                     {{"type", "directional"}, {"intensity", 3}}});
    b.node({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const float h = std::sqrt(0.5f);  // rotate -90 degrees about X: -Z turns to -Y (pointing down)
    b.node({{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    const Scene s = load_gltf(b.write("lights.gltf"));
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].type, Light::Type::Point);
    EXPECT_EQ(s.lights[0].position, glm::dvec3(1, 2, 3));
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 50.0f);
    EXPECT_FLOAT_EQ(s.lights[0].range, 4.0f);
    EXPECT_EQ(s.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_EQ(s.lights[1].type, Light::Type::Spot);
    EXPECT_NEAR(s.lights[1].direction.y, -1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(s.lights[1].outer_cone, 0.3f);
    EXPECT_EQ(s.lights[2].type, Light::Type::Directional);
    EXPECT_NEAR(s.lights[2].direction.z, -1.0f, 1e-6f);
}

TEST(GltfLoader, MaterialsAndTextureSampler) {
    GltfBuilder b;
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1, 1}}}},
                                       {"emissiveFactor", {1, 0, 0}}, {"doubleSided", true}}});
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}, {"material", 0}})}});
    const Scene s = load_gltf(b.write("material.gltf"));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].base_color, glm::vec4(0.5f, 0.25f, 1, 1));
    EXPECT_TRUE(s.materials[0].double_sided);
    EXPECT_TRUE(s.uses_emission());
    EXPECT_FALSE(s.uses_textures());
}

TEST(GltfLoader, MinFilterNamesTheFilterWithinAndBetweenMipLevels) {
    struct Case {
        int min_filter;
        Filter within;
        MipmapMode between;
    };
    const Case cases[] = {{9728, Filter::Nearest, MipmapMode::None},    {9729, Filter::Linear, MipmapMode::None},
                          {9984, Filter::Nearest, MipmapMode::Nearest}, {9985, Filter::Linear, MipmapMode::Nearest},
                          {9986, Filter::Nearest, MipmapMode::Linear},  {9987, Filter::Linear, MipmapMode::Linear}};
    std::vector<std::uint8_t> pixels;
    test::append(pixels, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
    test::write_bytes("min_filter.png", test::png_rgb(2, 2, pixels));
    for (const Case& c : cases) {
        GltfBuilder b;
        const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        const int uv = b.accessor(std::vector<float>{0, 0, 1, 0, 0, 1}, 5126, "VEC2", 3);
        b.doc["images"] = json::array({{{"uri", "min_filter.png"}}});
        b.doc["samplers"] = json::array({{{"minFilter", c.min_filter}}});
        b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
        b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv}}}, {"material", 0}})}});
        const Scene s = load_gltf(b.write("min_filter.gltf"));
        ASSERT_EQ(s.textures.size(), 1u);
        EXPECT_EQ(s.textures[0].sampler.min_filter, c.within) << c.min_filter;
        EXPECT_EQ(s.textures[0].sampler.mipmap, c.between) << c.min_filter;
        EXPECT_EQ(s.textures[0].sampler.mag_filter, Filter::Linear) << "no magFilter: LINEAR";
        EXPECT_EQ(s.textures[0].levels(), 2) << "2x2, then 1x1";
    }
}

TEST(GltfLoader, OcclusionTexturesAreLinearAndBaseColourTexturesSrgb) {
    // One image, 50 % sRGB grey (188), as both base colour and occlusion: two decodings.
    std::vector<std::uint8_t> pixels;
    test::append(pixels, {188, 188, 188});
    test::write_bytes("grey.png", test::png_rgb(1, 1, pixels));
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int uv = b.accessor(std::vector<float>{0, 0, 1, 0, 0, 1}, 5126, "VEC2", 3);
    b.doc["images"] = json::array({{{"uri", "grey.png"}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                       {"occlusionTexture", {{"index", 0}, {"strength", 0.5}}}}});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv}}}, {"material", 0}})}});
    const Scene s = load_gltf(b.write("occlusion.gltf"));
    const Material& m = s.materials.at(0);
    ASSERT_GE(m.base_color_texture, 0);
    ASSERT_GE(m.occlusion_texture, 0);
    EXPECT_NE(m.base_color_texture, m.occlusion_texture);
    EXPECT_NEAR(s.textures[static_cast<std::size_t>(m.base_color_texture)].texels[0].r, 0.5f, 0.01f) << "sRGB-decoded";
    EXPECT_NEAR(s.textures[static_cast<std::size_t>(m.occlusion_texture)].texels[0].r, 188.0f / 255.0f, 1e-4f) << "linear";
    EXPECT_FLOAT_EQ(m.occlusion_strength, 0.5f);
    EXPECT_TRUE(s.uses_occlusion());
}

TEST(GltfLoader, ExternalBufferAndImageFiles) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int uv = b.accessor(std::vector<float>{0, 0, 1, 0, 0, 1}, 5126, "VEC2", 3);
    b.doc["images"] = json::array({{{"uri", "ext_texture.png"}}});
    b.doc["samplers"] = json::array({{{"magFilter", 9728}, {"wrapS", 33071}}});
    b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}, {"TEXCOORD_0", uv}}}, {"material", 0}})}});
    // A 2x1 texture: red, then 50 % grey (sRGB 188 ~ linear 0.5).
    std::vector<std::uint8_t> pixels;
    test::append(pixels, {255, 0, 0, 188, 188, 188});
    test::write_bytes("ext_texture.png", test::png_rgb(2, 1, pixels));
    test::write_bytes("ext_buffer.bin", b.blob);
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.blob.size()}, {"uri", "ext_buffer.bin"}}});
    const Scene s = load_gltf(test::write_text("external.gltf", d.dump()));
    ASSERT_EQ(s.textures.size(), 1u);
    const Texture& t = s.textures[0];
    ASSERT_EQ(t.width, 2);
    EXPECT_FLOAT_EQ(t.texels[0].r, 1.0f);
    EXPECT_NEAR(t.texels[1].g, 0.5f, 0.01f) << "textures are decoded from sRGB to linear";
    EXPECT_EQ(t.sampler.mag_filter, Filter::Nearest);
    EXPECT_EQ(t.sampler.wrap_s, Wrap::ClampToEdge);
    EXPECT_EQ(t.sampler.wrap_t, Wrap::Repeat);
    // No minFilter: the renderer's choice, trilinear; the chain is built at load (2x1 -> 1x1).
    EXPECT_EQ(t.sampler.min_filter, Filter::Linear);
    EXPECT_EQ(t.sampler.mipmap, MipmapMode::Linear);
    ASSERT_EQ(t.mips.size(), 1u);
    EXPECT_NEAR(t.mips[0].texels[0].r, 0.5f * (t.texels[0].r + t.texels[1].r), 1e-6f);
    EXPECT_TRUE(s.uses_textures());
    EXPECT_EQ(s.meshes[0].uv0[1], glm::vec2(1, 0));
}

TEST(GltfLoader, BinaryGlb) {
    GltfBuilder b;
    b.add_triangle_node({{"translation", {0, 0, -3}}});
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.blob.size()}}});
    std::string text = d.dump();
    while (text.size() % 4) text += ' ';
    std::vector<std::uint8_t> bin = b.blob;
    while (bin.size() % 4) bin.push_back(0);
    std::vector<std::uint8_t> glb;
    auto le32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) glb.push_back(static_cast<std::uint8_t>(v >> (8 * i))); };
    le32(0x46546C67u);  // "glTF"
    le32(2);
    le32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    le32(static_cast<std::uint32_t>(text.size()));
    le32(0x4E4F534Au);  // "JSON"
    glb.insert(glb.end(), text.begin(), text.end());
    le32(static_cast<std::uint32_t>(bin.size()));
    le32(0x004E4942u);  // "BIN\0"
    glb.insert(glb.end(), bin.begin(), bin.end());
    const Scene s = load_gltf(test::write_bytes("scene.glb", glb));
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(glm::dvec3(s.instances[0].world[3]), glm::dvec3(0, 0, -3));
}

TEST(GltfLoaderErrors, MissingFileNamesThePath) { expect_error("/nonexistent/scene.gltf", {"/nonexistent/scene.gltf"}); }

TEST(GltfLoaderErrors, MalformedJson) {
    expect_error(test::write_text("bad.gltf", "{ \"asset\": { \"version\": \"2.0\" "), {"bad.gltf"});
}

TEST(GltfLoaderErrors, IndexPastVertexCountNamesTheAccessor) {
    GltfBuilder b;
    const int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int i = b.accessor(std::vector<std::uint16_t>{0, 1, 7}, 5123, "SCALAR", 3);
    b.node({{"mesh", b.mesh({{"attributes", {{"POSITION", p}}}, {"indices", i}})}});
    expect_error(b.write("index_oob.gltf"), {"index_oob.gltf", "accessors[1]", "index value 7"});
}

TEST(GltfLoaderErrors, AccessorCountPastBufferView) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["accessors"][0]["count"] = 1000;
    expect_error(b.write("count_oob.gltf"), {"count_oob.gltf", "accessors[0].count"});
}

TEST(GltfLoaderErrors, BufferViewPastBuffer) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["bufferViews"][0]["byteLength"] = 100000;
    expect_error(b.write("view_oob.gltf"), {"view_oob.gltf"});
}

TEST(GltfLoaderErrors, WrongAccessorTypeForPosition) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["accessors"][0]["type"] = "VEC2";
    expect_error(b.write("type.gltf"), {"type.gltf", "accessors[0].type"});
}

TEST(GltfLoaderErrors, NodeCycle) {
    GltfBuilder b;
    b.node({{"children", {1}}});
    b.node({{"children", {0}}}, false);
    expect_error(b.write("cycle.gltf"), {"cycle.gltf", "cycle"});
}

TEST(GltfLoaderErrors, NanInMatrix) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["nodes"][0]["scale"] = {1e30, 1e30, 1e30};
    b.node({{"children", {0}}, {"scale", {1e30, 1e30, 1e30}}});
    b.doc["scenes"][0]["nodes"] = {1};
    expect_error(b.write("inf.gltf"), {"inf.gltf", "nodes[0]", "NaN or infinite"});
}

TEST(GltfLoaderErrors, RequiredExtensionNotSupported) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    expect_error(b.write("ext.gltf"), {"ext.gltf", "KHR_draco_mesh_compression"});
}

TEST(GltfLoaderErrors, MissingTextureImageFile) {
    GltfBuilder b;
    b.add_triangle_node();
    b.doc["images"] = json::array({{{"uri", "does_not_exist.png"}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    expect_error(b.write("missing_tex.gltf"), {"missing_tex.gltf", "does_not_exist.png"});
}

// A buffer Tessera cannot have (remote, or no uri in a .gltf) is valid while nothing reads it
// (the valid corpus); a draw that reads it is refused, naming the buffer and why.
TEST(GltfLoaderErrors, ReadingARemoteBufferNamesIt) {
    GltfBuilder b;
    b.add_triangle_node();
    const std::string path = b.write("remote_read.gltf");
    json d = json::parse(std::ifstream(path));
    d["buffers"].push_back({{"byteLength", 64}, {"uri", "https://example.com/data.bin"}});
    d["bufferViews"][0]["buffer"] = 1;
    expect_error(test::write_text("remote_read2.gltf", d.dump()),
                 {"remote_read2.gltf", "bufferViews[0].buffer", "buffers[1]", "remote URIs are not fetched"});
}

TEST(GltfLoaderErrors, ReadingABufferWithoutUriNamesIt) {
    GltfBuilder b;
    b.add_triangle_node();
    const std::string path = b.write("nouri_read.gltf");
    json d = json::parse(std::ifstream(path));
    d["buffers"].push_back({{"byteLength", 64}});
    d["bufferViews"][1]["buffer"] = 1;
    expect_error(test::write_text("nouri_read2.gltf", d.dump()), {"bufferViews[1].buffer", "buffers[1]", "has no uri"});
}


}  // namespace
}  // namespace tessera
