// The G-buffer fragment shader's lane instantiations (shaders_cpp/gbuffer.cpp, on a span of a
// row that runs of several triangles share) against its scalar instantiation: bit for bit for every run length and
// instruction set this CPU has, with zero, tiny, huge and NaN normals and the double-sided
// flip; and whole frames, lanes against --scalar-shaders, with overlapping, back-facing,
// emissive, textured, metal-rough and normal-mapped draws.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/color.hpp"
#include "core/rng.hpp"
#include "pipeline/renderer.hpp"
#include "raster/tile_raster.hpp"
#include "scene/analytic_scenes.hpp"
#include "scene/cornell.hpp"
#include "scene/mip_chain.hpp"
#include "shaders_cpp/gbuffer.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

// Corner varyings laid out as the pass packs them: position (3) then normal (3).
constexpr int kStride = 6;

std::vector<float> corners_with_normals(Pcg32& rng, const glm::vec3 normal[3]) {
    std::vector<float> c;
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) c.push_back((rng.next_float() - 0.5f) * 20.0f);
        for (int i = 0; i < 3; ++i) c.push_back(normal[k][i]);
    }
    return c;
}

// A span of `count` pixels that runs of several triangles (1 to 5 pixels each, their own
// corners) share, interpolated run by run and shaded as one span, against the scalar shader
// on each pixel's own triangle.
void expect_row_matches_shader(simd::Isa isa, const glm::vec3 normals[3], bool flip, int count, int x0, Pcg32& rng,
                               const std::string& what) {
    std::vector<float> w[3];
    for (int i = 0; i < count; ++i) {
        float a = rng.next_float(), b = rng.next_float() * (1.0f - a);
        if (i % 7 == 3) a = 1.0f, b = 0.0f;  // on a corner
        w[0].push_back(a), w[1].push_back(b), w[2].push_back(1.0f - a - b);
    }
    std::vector<std::vector<float>> corners;  // each run's
    std::vector<int> run_of;                  // each pixel's run
    while (static_cast<int>(run_of.size()) < count) {
        corners.push_back(corners_with_normals(rng, normals));
        const int length = 1 + static_cast<int>(rng.next_u32() % 5);
        for (int i = 0; i < length && static_cast<int>(run_of.size()) < count; ++i) run_of.push_back(static_cast<int>(corners.size()) - 1);
    }
    ImageRGBA32F position(x0 + count, 1);
    ImageRGB32F normal(x0 + count, 1);
    ImageRGBA8 albedo(x0 + count, 1);
    shaders::GBufferUniforms u;
    u.double_sided = flip;
    u.base_color = {0.2f, 0.4f, 0.6f, 0.8f};
    const shaders::GBufferSlots slots{0, 3, -1, -1, -1};
    std::vector<float> inputs(shaders::GBufferSpanInputs::kArrays * static_cast<std::size_t>(count), std::numeric_limits<float>::quiet_NaN());
    const shaders::GBufferSpanInputs in = shaders::GBufferSpanInputs::over(inputs.data(), count, x0);
    const shaders::GBufferTargets targets{&position, &normal, &albedo, nullptr};
    simd::with_lane_type(isa, [&]<class Float>() {
        for (int i = 0; i < count;) {
            int end = i + 1;
            while (end < count && run_of[static_cast<std::size_t>(end)] == run_of[static_cast<std::size_t>(i)]) ++end;
            const std::vector<float>& c = corners[static_cast<std::size_t>(run_of[static_cast<std::size_t>(i)])];
            const shaders::GBufferRun run{x0 + i, 0, end - i, !flip, {&w[0][static_cast<std::size_t>(i)], &w[1][static_cast<std::size_t>(i)],
                                          &w[2][static_cast<std::size_t>(i)]}, c.data(), kStride, slots, {}};
            shaders::gbuffer_interpolate<Float>(run, u, in);
            i = end;
        }
        shaders::gbuffer_shade<Float>({x0, 0, count, !flip, slots, in}, u, targets);
    });

    raster::SetupTriangle t;
    t.front_facing = !flip;
    float interpolated[raster::kMaxVaryings];
    for (int i = 0; i < count; ++i) {
        const std::vector<float>& c = corners[static_cast<std::size_t>(run_of[static_cast<std::size_t>(i)])];
        const raster::Fragment f = raster::make_fragment(t, x0 + i, 0, 0.5f, w[0][static_cast<std::size_t>(i)],
                                                         w[1][static_cast<std::size_t>(i)], w[2][static_cast<std::size_t>(i)],
                                                         c.data(), kStride, interpolated);
        const shaders::GBufferVaryings v{{f.varyings[0], f.varyings[1], f.varyings[2]}, {f.varyings[3], f.varyings[4], f.varyings[5]}, {}};
        const shaders::GBufferFragmentOutput o = shaders::gbuffer_fragment({v, f.front_facing}, u);
        const glm::vec4 p(o.view_position, 1.0f);
        ASSERT_EQ(std::memcmp(&position.at(x0 + i, 0), &p, sizeof p), 0)
            << what << " " << simd::isa_name(isa) << " pixel " << i << " of " << count;
        ASSERT_EQ(std::memcmp(&normal.at(x0 + i, 0), &o.view_normal, sizeof o.view_normal), 0)
            << what << " " << simd::isa_name(isa) << " pixel " << i << " of " << count << ": (" << normal.at(x0 + i, 0).x
            << ", " << normal.at(x0 + i, 0).y << ", " << normal.at(x0 + i, 0).z << ") against ("
            << o.view_normal.x << ", " << o.view_normal.y << ", " << o.view_normal.z << ")";
        const glm::u8vec4 a(unorm8(linear_to_srgb(o.albedo.r)), unorm8(linear_to_srgb(o.albedo.g)), unorm8(linear_to_srgb(o.albedo.b)), unorm8(o.albedo.a));
        ASSERT_EQ(albedo.at(x0 + i, 0), a) << what << " " << simd::isa_name(isa) << " pixel " << i;
    }
}

TEST(GBufferWide, EqualsTheScalarShaderBitForBit) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    struct Normals {
        const char* name;
        glm::vec3 n[3];
    };
    const Normals cases[] = {
        {"unit", {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, -0.28f, 0.96f}}},
        {"unnormalised", {{3, 1, 2}, {0.01f, 0.02f, 0.03f}, {-5, 4, 1}}},
        {"cancelling", {{1, 0, 0}, {-1, 0, 0}, {1e-30f, 0, 0}}},
        {"zero", {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}},
        {"tiny", {{1e-21f, 0, 0}, {0, 1e-22f, 0}, {0, 0, 3e-21f}}},
        {"subnormal", {{1e-39f, 1e-40f, 0}, {0, 1e-39f, 0}, {0, 0, 1e-41f}}},
        {"huge", {{3e38f, 3e38f, 0}, {2e38f, 0, 3e38f}, {0, 3e38f, 3e38f}}},
        {"nan", {{nan, 0, 1}, {0, 0, 1}, {0, 1, 0}}},
        {"inf", {{inf, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
    };
    Pcg32 rng(7);
    for (const simd::Isa isa : simd::available_isas())
        for (const Normals& c : cases)
            for (const bool flip : {false, true})
                for (int count = 1; count <= 37; ++count)
                    expect_row_matches_shader(isa, c.n, flip, count, count % 5, rng, c.name);
}

// A frame with a back-facing double-sided quad, an emissive quad in front of part of it, a
// mesh whose normals cancel or are zero, and a textured quad (pixel by pixel, through the
// shader): every target the same bits on both paths.
Scene mixed_scene() {
    Scene s;
    s.source = "gbuffer_wide_test";
    Material two_sided;
    two_sided.base_color = {0.3f, 0.5f, 0.7f, 0.9f};
    two_sided.double_sided = true;
    Material glowing;
    glowing.base_color = {0.8f, 0.2f, 0.1f, 1.0f};
    glowing.emissive = {2.0f, 1.0f, 0.5f};
    Material textured;
    textured.base_color_texture = 0;
    Material noisy;  // minified, seen at a grazing angle: trilinear and anisotropic lookups
    noisy.base_color_texture = 1;
    noisy.occlusion_texture = 1;  // and its red channel as baked AO
    noisy.occlusion_strength = 0.7f;
    noisy.metallic = 0.8f, noisy.roughness = 0.6f;
    noisy.metallic_roughness_texture = 1;  // and its B, G channels as metallic, roughness
    noisy.normal_texture = 1;              // and as a normal map, through the mesh's tangents
    noisy.normal_scale = 0.5f;
    s.materials = {two_sided, glowing, textured, noisy};
    Texture checker;
    checker.width = checker.height = 2;
    checker.texels = {glm::vec4(1, 0, 0, 1), glm::vec4(0, 1, 0, 1), glm::vec4(0, 0, 1, 1), glm::vec4(1, 1, 1, 1)};
    checker.sampler.mag_filter = checker.sampler.min_filter = Filter::Nearest;
    s.textures.push_back(checker);
    Texture noise;
    noise.width = noise.height = 64;
    Pcg32 rng(3);
    for (int i = 0; i < 64 * 64; ++i) noise.texels.emplace_back(rng.next_float(), rng.next_float(), rng.next_float(), 1.0f);
    build_mip_chain(noise);
    s.textures.push_back(noise);
    test::add_quad(s, {-1, -1, 0}, {0, 2, 0}, {2, 0, 0}, 0);  // faces -z, away from the camera
    test::add_quad(s, {-0.5f, -0.5f, 0.3f}, {1.2f, 0, 0}, {0, 0.8f, 0}, 1);
    Mesh odd;
    odd.name = "odd_normals";
    odd.positions = {{-0.9f, 0.2f, 0.5f}, {0.1f, 0.2f, 0.5f}, {-0.4f, 0.9f, 0.5f}, {0.6f, 0.9f, 0.5f}};
    odd.normals = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    odd.indices = {0, 1, 2, 1, 3, 2};
    odd.colors0 = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 1, 1, 1}};  // COLOR_0: a varying of its own
    odd.material = 1;
    s.meshes.push_back(odd);
    s.instances.push_back({static_cast<int>(s.meshes.size()) - 1, glm::mat4(1.0f), odd.name});
    test::add_quad(s, {0.2f, -0.9f, 0.1f}, {0.7f, 0, 0}, {0, 0.6f, 0}, 2);
    s.meshes.back().uv0 = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
    test::add_quad(s, {-3.0f, -1.2f, 2.0f}, {6.0f, 0, 0}, {0, 0.4f, -40.0f}, 3);
    s.meshes.back().uv0 = {{0, 0}, {8, 0}, {8, 90}, {0, 90}};
    // Tangents of both handedness, one unnormalised and one along the normal (no frame there).
    s.meshes.back().tangents = {{1, 0, 0, 1}, {3, 0, 0.1f, -1}, {1, 0, 0, 1}, {0, 0.01f, 0.4f, -1}};
    s.cameras.push_back(test::look_at({0.1f, 0.05f, 3.0f}, {0, 0, 0}, 50.0f));
    return s;
}

template <class Texel>
void expect_same(const std::optional<Image<Texel>>& a, const std::optional<Image<Texel>>& b, const char* name) {
    ASSERT_EQ(a.has_value(), b.has_value()) << name;
    if (!a) return;
    ASSERT_EQ(a->bytes(), b->bytes()) << name;
    EXPECT_EQ(std::memcmp(a->data(), b->data(), a->bytes()), 0) << name << " differs between the paths";
}

TEST(GBufferWidePath, WholeFramesAreTheSameOnBothPaths) {
    const std::pair<Scene, int> cases[] = {{mixed_scene(), 1}, {mixed_scene(), 8}, {make_cornell_box(), 1}};  // (scene, anisotropy)
    for (const auto& [scene, anisotropy] : cases) {
        RenderSettings s;
        s.anisotropy = anisotropy;
        s.width = 157;
        s.height = 93;
        s.threads = 2;
        s.tile = 32;
        s.outputs = {"depth", "position", "normal", "albedo", "lighting"};  // lighting reads emissive (and material)
        const FrameResult wide = render_frame(scene, s);
        s.scalar_shaders = true;
        const FrameResult scalar = render_frame(scene, s);
        EXPECT_EQ(wide.report.shader_path("gbuffer_shading"), simd::isa_name(simd::available_isas().front())) << scene.source;
        EXPECT_EQ(scalar.report.shader_path("gbuffer_shading"), "scalar") << scene.source;
        expect_same(wide.buffers.depth, scalar.buffers.depth, "depth");
        expect_same(wide.buffers.position, scalar.buffers.position, "position");
        expect_same(wide.buffers.normal, scalar.buffers.normal, "normal");
        expect_same(wide.buffers.albedo, scalar.buffers.albedo, "albedo");
        expect_same(wide.buffers.emissive, scalar.buffers.emissive, "emissive");
        expect_same(wide.buffers.occlusion, scalar.buffers.occlusion, "occlusion");
        expect_same(wide.buffers.material, scalar.buffers.material, "material");
        EXPECT_EQ(wide.buffers.material.has_value(), scene.uses_metallic_roughness()) << scene.source;
        expect_same(wide.buffers.lighting, scalar.buffers.lighting, "lighting");
    }
}

}  // namespace
}  // namespace tessera
