// The whole frame: no NaN anywhere, bit-identical results for any thread count and tile
// size, and passes/buffers/varyings left out when nothing needs them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/color.hpp"
#include "core/error.hpp"
#include "image_checks.hpp"
#include "io/frame_pictures.hpp"
#include "pipeline/renderer.hpp"
#include "scene/analytic_scenes.hpp"
#include "scene/cornell.hpp"
#include "scene/gltf_loader.hpp"
#include "shaders_cpp/lighting.hpp"
#include "simd/isa.hpp"

namespace tessera {
namespace {

using test::count_nonfinite;

const std::string kScenes = TESSERA_TEST_SCENES_DIR;

RenderSettings small(unsigned threads = 2, raster::TileSize tile = 64) {
    RenderSettings s;
    s.width = 120;
    s.height = 80;
    s.threads = threads;
    s.tile = tile;
    return s;
}

template <class T>
bool same_bits(const std::optional<Image<T>>& a, const std::optional<Image<T>>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    return a->width() == b->width() && a->height() == b->height() && std::memcmp(a->data(), b->data(), a->bytes()) == 0;
}

void expect_identical(const FrameBuffers& a, const FrameBuffers& b, const std::string& what) {
    EXPECT_TRUE(same_bits(a.depth, b.depth)) << what << ": depth";
    EXPECT_TRUE(same_bits(a.position, b.position)) << what << ": position";
    EXPECT_TRUE(same_bits(a.normal, b.normal)) << what << ": normal";
    EXPECT_TRUE(same_bits(a.albedo, b.albedo)) << what << ": albedo";
    EXPECT_TRUE(same_bits(a.ssao, b.ssao)) << what << ": ssao";
    EXPECT_TRUE(same_bits(a.ssao_blur, b.ssao_blur)) << what << ": ssao_blur";
    EXPECT_TRUE(same_bits(a.lighting, b.lighting)) << what << ": lighting";
    EXPECT_TRUE(same_bits(a.final, b.final)) << what << ": final";
}

std::vector<std::string> pass_names(const FrameReport& r) {
    std::vector<std::string> n;
    for (const auto& p : r.passes) n.push_back(p.name);
    return n;
}

bool has_buffer(const FrameReport& r, const std::string& name) {
    return std::any_of(r.buffers.begin(), r.buffers.end(), [&](const BufferInfo& b) { return b.name == name; });
}

class SceneTest : public testing::TestWithParam<std::string> {
protected:
    Scene load() const { return GetParam() == "cornell" ? make_cornell_box() : load_gltf(kScenes + "/" + GetParam()); }
};

TEST_P(SceneTest, NoNanOrInfInAnyBufferAndAoInUnitInterval) {
    const FrameResult f = render_frame(load(), small());
    const FrameBuffers& b = f.buffers;
    ASSERT_TRUE(b.depth && b.position && b.normal && b.ssao && b.ssao_blur && b.lighting && b.final);
    EXPECT_EQ(count_nonfinite(*b.depth), 0);
    EXPECT_EQ(count_nonfinite(*b.position), 0);
    EXPECT_EQ(count_nonfinite(*b.normal), 0);
    EXPECT_EQ(count_nonfinite(*b.ssao), 0);
    EXPECT_EQ(count_nonfinite(*b.ssao_blur), 0);
    EXPECT_EQ(count_nonfinite(*b.lighting), 0);
    int covered = 0;
    for (int y = 0; y < 80; ++y)
        for (int x = 0; x < 120; ++x) {
            ASSERT_GE(b.ssao->at(x, y), 0.0f);
            ASSERT_LE(b.ssao->at(x, y), 1.0f);
            ASSERT_GE(b.ssao_blur->at(x, y), 0.0f);
            ASSERT_LE(b.ssao_blur->at(x, y), 1.0f);
            if (b.position->at(x, y).w != 0.0f) {
                ++covered;
                EXPECT_NEAR(glm::length(b.normal->at(x, y)), 1.0f, 1e-4f);
                EXPECT_LT(b.position->at(x, y).z, 0.0f) << "in front of the camera: view z < 0";
                EXPECT_LT(b.depth->at(x, y), 1.0f);
            } else {
                EXPECT_EQ(b.depth->at(x, y), 1.0f);
            }
        }
    EXPECT_GT(covered, 120 * 80 / 5);
}

// Every stage's shader, for the frame's path: the scalar instantiation, or the lanes.
void expect_paths(const FrameResult& f, const std::string& path, const std::string& what) {
    for (const char* stage : {"gbuffer_shading", "ssao", "blur", "lighting", "composite"})
        EXPECT_EQ(f.report.shader_path(stage), path) << stage << ", " << what;
}

TEST_P(SceneTest, BitIdenticalForAnyThreadCountTileSizeAndLaneWidth) {
    const Scene scene = load();
    const FrameResult ref = render_frame(scene, small(0, 64));
    expect_paths(ref, "scalar", "threads 0");
    // Squares, the default's bands (wider than the image), and a rectangle taller than wide.
    for (unsigned threads : {0u, 1u, 2u, 4u, 8u})
        for (const raster::TileSize tile : {raster::TileSize(16), raster::TileSize(64), raster::TileSize(128), RenderSettings{}.tile,
                                            raster::TileSize(24, 40)}) {
            if (threads == 0 && tile == raster::TileSize(64)) continue;
            const FrameResult f = render_frame(scene, small(threads, tile));
            const std::string what =
                "threads " + std::to_string(threads) + " tile " + std::to_string(tile.width) + "x" + std::to_string(tile.height);
            expect_paths(f, threads == 0 ? "scalar" : simd::isa_name(simd::available_isas().front()), what);
            expect_identical(ref.buffers, f.buffers, what);
        }
    // Every lane width this CPU runs, against the scalar instantiation.
    for (simd::Isa isa : simd::available_isas()) {
        RenderSettings s = small(2, 64);
        s.lanes = simd::isa_name(isa);
        const FrameResult f = render_frame(scene, s);
        expect_paths(f, s.lanes, "--lanes " + s.lanes);
        expect_identical(ref.buffers, f.buffers, "--lanes " + s.lanes);
    }
}

INSTANTIATE_TEST_SUITE_P(OwnedScenes, SceneTest, testing::Values("cornell", "blocks.gltf", "textured_ortho.gltf"),
                         [](const auto& info) {
                             std::string n = info.param;
                             std::replace(n.begin(), n.end(), '.', '_');
                             return n;
                         });

// --ao-apply all is the lecture's last step: the lighting without AO, times the blurred AO,
// pixel for pixel and bit for bit, on the scalar and the lane instantiations.
TEST(AoApply, AllIsTheLightingWithoutAoTimesTheBlurredAo) {
    for (const char* scene : {"cornell", "textured_ortho.gltf"})
        for (unsigned threads : {0u, 2u}) {
            SCOPED_TRACE(std::string(scene) + ", threads " + std::to_string(threads));
            const Scene sc = std::string(scene) == "cornell" ? make_cornell_box() : load_gltf(kScenes + "/" + scene);
            RenderSettings s = small(threads);
            s.ao_apply = shaders::AoApply::All;
            const FrameResult all = render_frame(sc, s);
            s.ssao.enabled = false;
            const FrameResult none = render_frame(sc, s);
            s.ssao.enabled = true;
            s.ao_apply = shaders::AoApply::Ambient;
            const FrameResult ambient = render_frame(sc, s);
            ASSERT_TRUE(all.buffers.lighting && none.buffers.lighting && all.buffers.ssao_blur && ambient.buffers.lighting);
            int wrong = 0, darker_than_ambient = 0, occluded = 0;
            for (int y = 0; y < s.height; ++y)
                for (int x = 0; x < s.width; ++x) {
                    const float ao = all.buffers.ssao_blur->at(x, y);
                    const glm::vec3 want = none.buffers.lighting->at(x, y) * ao;
                    const glm::vec3 got = all.buffers.lighting->at(x, y);
                    if (std::memcmp(&want, &got, sizeof got) != 0 && ++wrong <= 3)
                        ADD_FAILURE() << "pixel (" << x << ", " << y << "): " << got.r << " " << got.g << " " << got.b << ", expected "
                                      << want.r << " " << want.g << " " << want.b;
                    if (all.buffers.position->at(x, y).w == 0.0f || !(ao < 0.99f)) continue;
                    ++occluded;
                    darker_than_ambient += got.r + got.g + got.b < glm::dot(ambient.buffers.lighting->at(x, y), glm::vec3(1.0f));
                }
            EXPECT_EQ(wrong, 0);
            EXPECT_GT(occluded, 0) << "the test needs occluded pixels";
            EXPECT_GT(darker_than_ambient, occluded / 2) << "darkening direct light too should darken most occluded pixels more";
        }
}

// glTF 2.0, 3.7.4: a node whose global transform has a negative determinant has clockwise
// front faces. The Cornell box mirrored in x (instances and lights), seen from the mirrored
// camera, is the original image mirrored: no face culled that was drawn, no normal flipped.
TEST(MirroredInstances, KeepTheirFrontFaces) {
    const Scene original = make_cornell_box();
    Scene mirrored = original;
    const glm::dmat4 flip = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
    for (MeshInstance& inst : mirrored.instances) inst.world = flip * inst.world;
    for (Light& l : mirrored.lights) l.position.x = -l.position.x, l.direction.x = -l.direction.x;
    for (Camera& c : mirrored.cameras) c.world = flip * c.world * flip;  // a mirrored view, itself a rotation
    ASSERT_TRUE(mirrored.instances.front().mirrored());
    ASSERT_FALSE(original.instances.front().mirrored());
    RenderSettings s = small();
    const FrameResult a = render_frame(original, s), b = render_frame(mirrored, s);
    EXPECT_EQ(b.report.triangles.culled, a.report.triangles.culled);
    int close = 0, covered = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            const glm::vec4 pa = a.buffers.position->at(x, y), pb = b.buffers.position->at(s.width - 1 - x, y);
            if (pa.w == 0.0f) continue;
            ++covered;
            const glm::ivec4 fa(a.buffers.final->at(x, y)), fb(b.buffers.final->at(s.width - 1 - x, y));
            // The normal, in view space, mirrored: x negated, y and z the same.
            const glm::vec3 na = a.buffers.normal->at(x, y), nb = b.buffers.normal->at(s.width - 1 - x, y);
            close += pb.w != 0.0f && glm::length(glm::vec3(-nb.x, nb.y, nb.z) - na) < 1e-3f && glm::all(glm::lessThanEqual(glm::abs(fa - fb), glm::ivec4(3)));
        }
    // Only pixels on edges may differ: the fill rule and the snapping are not mirror-symmetric.
    EXPECT_GT(close, covered * 97 / 100) << close << " of " << covered << " covered pixels match the mirrored image";
}

TEST(FrameGraph, NoSsaoLeavesOutSsaoPassesAndBuffers) {
    RenderSettings s = small();
    s.ssao.enabled = false;
    const FrameResult f = render_frame(make_cornell_box(), s);
    const auto names = pass_names(f.report);
    for (const char* gone : {"ssao_kernel", "ssao", "blur"}) {
        EXPECT_EQ(std::count(names.begin(), names.end(), gone), 0) << gone;
        EXPECT_TRUE(std::any_of(f.report.skipped.begin(), f.report.skipped.end(),
                                [&](const SkippedPass& p) { return p.name == gone && p.reason == "--no-ssao"; }));
    }
    for (const char* gone : {"ssao", "ssao_blur", "ssao_kernel", "ssao_noise"}) EXPECT_FALSE(has_buffer(f.report, gone));
    EXPECT_FALSE(f.buffers.ssao || f.buffers.ssao_blur || f.buffers.ssao_kernel || f.buffers.ssao_noise);
    EXPECT_TRUE(f.buffers.final);
}

TEST(FrameGraph, DepthOnlyRunsTheGeometryPassWithoutVaryings) {
    RenderSettings s = small();
    s.outputs = {"depth"};
    const FrameResult f = render_frame(make_cornell_box(), s);
    EXPECT_EQ(pass_names(f.report), std::vector<std::string>{"gbuffer"});
    ASSERT_EQ(f.report.buffers.size(), 1u);
    EXPECT_EQ(f.report.buffers[0].name, "depth");
    EXPECT_TRUE(f.report.varyings.empty());
    // The depth is the same as a full frame's.
    const FrameResult full = render_frame(make_cornell_box(), small());
    EXPECT_TRUE(same_bits(f.buffers.depth, full.buffers.depth));
}

TEST(FrameGraph, BlurNoneFeedsRawAoToLighting) {
    RenderSettings s = small();
    s.blur = BlurMode::None;
    const FrameResult f = render_frame(make_cornell_box(), s);
    const auto names = pass_names(f.report);
    EXPECT_EQ(std::count(names.begin(), names.end(), "blur"), 0);
    EXPECT_TRUE(f.buffers.ssao);
    EXPECT_FALSE(f.buffers.ssao_blur);
}

TEST(FrameGraph, UvVaryingOnlyForTexturedScenes) {
    const FrameResult untextured = render_frame(make_cornell_box(), small());
    EXPECT_EQ(untextured.report.varyings, (std::vector<std::string>{"view_position", "view_normal"}));
    const FrameResult textured = render_frame(load_gltf(kScenes + "/textured_ortho.gltf"), small());
    EXPECT_EQ(textured.report.varyings, (std::vector<std::string>{"view_position", "view_normal", "uv0"}));
}

TEST(FrameGraph, EmissiveBufferOnlyForEmissiveScenes) {
    EXPECT_TRUE(render_frame(make_cornell_box(), small()).buffers.emissive);
    EXPECT_FALSE(render_frame(load_gltf(kScenes + "/blocks.gltf"), small()).buffers.emissive);
}

// frame.json's left_out says what the geometry pass did not do, and why.
TEST(FrameGraph, TheReportListsWhatTheGeometryPassLeftOutAndWhy) {
    auto reason = [](const FrameResult& f, const std::string& what) {
        for (const LeftOut& l : f.report.left_out)
            if (l.what == what) return l.reason;
        return std::string("(not left out)");
    };
    const FrameResult cornell = render_frame(make_cornell_box(), small());
    EXPECT_EQ(reason(cornell, "varying uv0 and texture filtering"), "no material has a texture (with TEXCOORD_0)");
    EXPECT_EQ(reason(cornell, "buffer emissive"), "(not left out)");
    EXPECT_EQ(reason(cornell, "varying view_normal"), "(not left out)");
    const FrameResult blocks = render_frame(load_gltf(kScenes + "/blocks.gltf"), small());
    EXPECT_EQ(reason(blocks, "buffer emissive"), "no material emits");
    const FrameResult textured = render_frame(load_gltf(kScenes + "/textured_ortho.gltf"), small());
    EXPECT_EQ(reason(textured, "varying uv0 and texture filtering"), "(not left out)");
    RenderSettings s = small();
    s.outputs = {"normal"};
    const FrameResult normals = render_frame(load_gltf(kScenes + "/textured_ortho.gltf"), s);
    EXPECT_EQ(reason(normals, "varying uv0 and texture filtering"), "no requested output reads a texture");
    EXPECT_EQ(reason(normals, "varying view_position"), "no requested output needs it");
    EXPECT_EQ(normals.report.varyings, std::vector<std::string>{"view_normal"});
}

// COLOR_0 multiplies the base colour; an occlusion texture is written to its own buffer
// (1 + strength (R - 1)) and darkens the ambient term like SSAO does.
TEST(Materials, VertexColoursAndBakedOcclusion) {
    Scene scene;
    scene.source = "materials_test";
    Texture occ;
    occ.width = occ.height = 1;
    occ.texels = {glm::vec4(0.25f, 0.9f, 0.9f, 1.0f)};
    scene.textures.push_back(occ);
    Material m;
    m.base_color = {0.8f, 0.8f, 0.8f, 1.0f};
    m.occlusion_texture = 0;
    m.occlusion_strength = 1.0f;
    scene.materials.push_back(m);
    test::add_quad(scene, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0);
    scene.meshes.back().uv0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene.meshes.back().colors0 = std::vector<glm::vec4>(4, glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
    scene.cameras.push_back(test::look_at({0, 0, 3}, {0, 0, 0}));
    RenderSettings s = small();
    s.ssao.enabled = false;
    const FrameResult f = render_frame(scene, s);
    ASSERT_TRUE(f.buffers.occlusion);
    const int cx = s.width / 2, cy = s.height / 2;
    EXPECT_FLOAT_EQ(f.buffers.occlusion->at(cx, cy), 0.25f);
    const glm::u8vec4 a = f.buffers.albedo->at(cx, cy);
    EXPECT_NEAR(srgb8_to_linear_table()[a.r], 0.8f, 0.01f);
    EXPECT_NEAR(srgb8_to_linear_table()[a.g], 0.4f, 0.01f);
    EXPECT_NEAR(srgb8_to_linear_table()[a.b], 0.2f, 0.01f);
    // The same frame without the texture: the lighting differs by the ambient term's 3/4.
    Scene bare = scene;
    bare.materials[0].occlusion_texture = -1;
    const FrameResult g = render_frame(bare, s);
    EXPECT_FALSE(g.buffers.occlusion);
    for (int c = 0; c < 3; ++c) {
        const float albedo = srgb8_to_linear_table()[a[c]];
        EXPECT_NEAR(g.buffers.lighting->at(cx, cy)[c] - f.buffers.lighting->at(cx, cy)[c], s.ambient * albedo * 0.75f, 1e-4f) << c;
    }
    // Strength scales the darkening toward 1.
    scene.materials[0].occlusion_strength = 0.5f;
    EXPECT_FLOAT_EQ(render_frame(scene, s).buffers.occlusion->at(cx, cy), 0.625f);
}

// SSAO and the baked AO combine by their minimum (lighting_inputs).
TEST(Materials, SsaoAndBakedOcclusionCombineByTheirMinimum) {
    ImageRGBA32F position(1, 1, glm::vec4(0, 0, -1, 1));
    ImageRGB32F normal(1, 1, glm::vec3(0, 0, 1));
    ImageRGBA8 albedo(1, 1, glm::u8vec4(255));
    for (const auto& [ssao, baked] : {std::pair{0.6f, 0.3f}, {0.2f, 0.9f}, {1.0f, 1.0f}}) {
        ImageR32F ao(1, 1, ssao), occ(1, 1, baked);
        const shaders::LightingImages images{position, normal, albedo, nullptr, &ao, &occ, nullptr};
        bool covered = false;
        EXPECT_EQ(shaders::lighting_inputs<float>(images, {0, 0, 1, 1}, covered).ambient_occlusion, std::min(ssao, baked));
        const shaders::LightingImages no_baked{position, normal, albedo, nullptr, &ao, nullptr, nullptr};
        EXPECT_EQ(shaders::lighting_inputs<float>(no_baked, {0, 0, 1, 1}, covered).ambient_occlusion, ssao);
    }
}

// The frame's pictures (what tessera render writes, tessera view shows and the stage viewer
// embeds) list every buffer the frame holds, emissive included where the scene emits, in
// pipeline order, each with its values whole.
TEST(FramePictures, ListEveryBufferTheFrameHoldsEmissiveWhereTheSceneEmits) {
    auto names = [](const FrameResult& f) {
        std::vector<std::string> n;
        for (const auto& p : io::frame_pictures(f)) n.push_back(p.name);
        return n;
    };
    const FrameResult cornell = render_frame(make_cornell_box(), small());
    EXPECT_EQ(names(cornell), (std::vector<std::string>{"albedo", "emissive", "normal", "position", "depth", "ssao", "ssao_blur", "lighting", "final"}));
    const std::vector<std::string> blocks = names(render_frame(load_gltf(kScenes + "/blocks.gltf"), small()));
    EXPECT_EQ(std::count(blocks.begin(), blocks.end(), "emissive"), 0);
    for (const auto& p : io::frame_pictures(cornell)) {
        if (p.name != "emissive") continue;
        const ImageRGB32F& e = *cornell.buffers.emissive;
        ASSERT_EQ(p.width, e.width());
        ASSERT_EQ(p.channels, 3);
        EXPECT_EQ(p.floats, &e.data()->x);
        EXPECT_TRUE(p.write_data);
        // The lamp emits (17, 12, 4): somewhere the picture is not black.
        const ImageRGBA8 pic = p.picture();
        EXPECT_TRUE(std::any_of(pic.texels().begin(), pic.texels().end(), [](glm::u8vec4 c) { return c.r > 0; }));
    }
}

TEST(FrameGraph, EmissiveOutputRefusedForAFrameWithoutEmission) {
    RenderSettings s = small();
    s.outputs = {"emissive"};
    EXPECT_TRUE(render_frame(make_cornell_box(), s).buffers.emissive);
    try {
        render_frame(load_gltf(kScenes + "/blocks.gltf"), s);
        FAIL() << "--outputs emissive accepted for a scene without emission";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("has no emissive material"), std::string::npos) << e.what();
    }
}

TEST(FrameGraph, ReportCountsTriangles) {
    const FrameResult f = render_frame(make_cornell_box(), small());
    const auto& t = f.report.triangles;
    EXPECT_EQ(t.submitted, 32u);  // 6 room quads + 2 blocks x 5 quads, 2 triangles each
    EXPECT_GT(t.culled, 0u);      // the blocks' back faces
    EXPECT_EQ(t.submitted, t.culled + t.binned);
}

TEST(Cornell, AoDarkensTheCornersAndTheBlocksBases) {
    RenderSettings s = small(2);
    s.width = 256;
    s.height = 256;
    const FrameResult f = render_frame(make_cornell_box(), s);
    const auto& ao = *f.buffers.ssao_blur;
    const auto& pos = *f.buffers.position;
    // Mean AO of back-wall pixels within 3 cm of the floor vs. the open middle of the wall.
    const glm::mat4 inv_view = glm::inverse(resolve_camera(make_cornell_box(), s).view);
    double crease = 0, open = 0;
    int nc = 0, no = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            if (pos.at(x, y).w == 0.0f) continue;
            const glm::vec3 w = glm::vec3(inv_view * glm::vec4(glm::vec3(pos.at(x, y)), 1.0f));
            if (w.z < 0.555f) continue;  // the back wall is the plane z = 0.5592
            if (w.y < 0.03f) { crease += ao.at(x, y); ++nc; }
            if (w.y > 0.2f && w.y < 0.35f && w.x > 0.1f && w.x < 0.45f) { open += ao.at(x, y); ++no; }
        }
    ASSERT_GT(nc, 10);
    ASSERT_GT(no, 10);
    EXPECT_LT(crease / nc, open / no - 0.1) << "crease " << crease / nc << " open floor " << open / no;
}

TEST(Settings, BadValuesNameTheOption) {
    auto expect_bad = [](RenderSettings s, const std::string& option) {
        try {
            render_frame(make_cornell_box(), s);
            ADD_FAILURE() << option;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(option), std::string::npos) << e.what();
        }
    };
    RenderSettings s = small();
    s.width = 0;
    expect_bad(s, "--width");
    s = small();
    s.height = 100000;
    expect_bad(s, "--height");
    s = small();
    s.ssao.samples = 0;
    expect_bad(s, "--ssao-samples");
    s = small();
    s.outputs = {"bogus"};
    expect_bad(s, "--outputs");
    s = small();
    s.camera = 3;
    expect_bad(s, "--camera 3");
}

// A pool kept across frames (bench, sweep) gives the frames a fresh pool gives, bit for bit,
// frame after frame; a pool of the wrong size is refused rather than used.
TEST(ThreadPoolReuse, FramesOnOnePoolEqualFramesOnFreshPools) {
    const Scene scene = make_cornell_box();
    const RenderSettings s = small(2);
    const FrameResult fresh = render_frame(scene, s);
    ThreadPool pool(2);
    for (int frame = 0; frame < 3; ++frame) {
        const FrameResult kept = render_frame(scene, s, pool);
        EXPECT_EQ(kept.buffers.final->texels(), fresh.buffers.final->texels()) << "frame " << frame;
        EXPECT_EQ(std::memcmp(kept.buffers.lighting->data(), fresh.buffers.lighting->data(), fresh.buffers.lighting->bytes()), 0)
            << "frame " << frame;
    }
    ThreadPool other(1);
    EXPECT_THROW(render_frame(scene, s, other), std::invalid_argument);
}

}  // namespace
}  // namespace tessera

namespace tessera {
namespace {

// The 8-bit sRGB encoding (the shader library's formula, used by the G-buffer's albedo and the
// composite) never steps down as the linear value grows, reaches every code, and clamps the edge
// cases: a display ramp without bands that go backwards.
TEST(Srgb, EncodingIsMonotonicAndReachesEveryCode) {
    auto from = [](std::uint32_t b) { float f; std::memcpy(&f, &b, 4); return f; };
    std::uint32_t one;
    const float f1 = 1.0f;
    std::memcpy(&one, &f1, 4);
    int previous = 0;
    std::vector<bool> seen(256, false);
    for (std::uint32_t b = 0; b <= one; b += 64) {
        const int code = unorm8(linear_to_srgb(from(b)));
        ASSERT_GE(code, previous) << "at " << from(b);
        previous = code;
        seen[static_cast<std::size_t>(code)] = true;
    }
    for (int k = 0; k < 256; ++k) EXPECT_TRUE(seen[static_cast<std::size_t>(k)]) << "code " << k;
    EXPECT_EQ(unorm8(linear_to_srgb(-1.0f)), 0);
    EXPECT_EQ(unorm8(linear_to_srgb(2.0f)), 255);
    EXPECT_EQ(unorm8(linear_to_srgb(std::numeric_limits<float>::infinity())), 255);
    EXPECT_EQ(unorm8(linear_to_srgb(std::numeric_limits<float>::quiet_NaN())), 0);
}

}  // namespace
}  // namespace tessera
