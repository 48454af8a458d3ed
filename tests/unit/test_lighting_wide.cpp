// The lighting shader's lane instantiations (shaders_cpp/lighting.cpp) against its scalar
// instantiation: bit for bit on every pixel, for every instruction set this CPU has, with point lights (with and without a range), spot and directional lights, emissive
// and AO inputs, both BRDFs (Blinn-Phong; metallic-roughness over metals, dielectrics and
// roughness 0), background, grazing and back-facing normals, and a light at the surface.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/color.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/lighting.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

shaders::LightingUniforms lights_of_every_kind() {
    shaders::LightingUniforms u;
    shaders::ViewLight point;
    point.position = {0.2f, 0.5f, -1.0f};
    point.intensity = {2.0f, 1.5f, 1.0f};
    u.lights.push_back(point);
    point.position = {-0.4f, 0.1f, -1.6f};
    point.range = 0.9f;
    u.lights.push_back(point);
    shaders::ViewLight spot;
    spot.type = shaders::ViewLight::Type::Spot;
    spot.position = {0.0f, 0.0f, -0.5f};
    spot.direction = glm::normalize(glm::vec3(0.1f, -0.2f, -1.0f));
    spot.intensity = {3.0f, 3.0f, 3.0f};
    spot.cos_inner = 0.95f;
    spot.cos_outer = 0.8f;
    u.lights.push_back(spot);
    shaders::ViewLight sun;
    sun.type = shaders::ViewLight::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, -0.2f));
    sun.intensity = {0.8f, 0.8f, 0.9f};
    u.lights.push_back(sun);
    u.ambient = glm::vec3(0.3f, 0.25f, 0.2f);
    return u;
}

void expect_same_as_scalar(int w, int h, bool with_emissive, bool with_ao, simd::Isa isa,
                           shaders::AoApply ao_apply = shaders::AoApply::Ambient, bool metallic_roughness = false) {
    SCOPED_TRACE(simd::isa_name(isa) + " " + std::to_string(w) + "x" + std::to_string(h) +
                 (ao_apply == shaders::AoApply::All ? " --ao-apply all" : "") + (metallic_roughness ? " --brdf metallic-roughness" : ""));
    Pcg32 rng(static_cast<std::uint64_t>(w * 7 + h));
    ImageRGBA32F position(w, h);
    ImageRGB32F normal(w, h), emissive(w, h), out(w, h, glm::vec3(-1.0f));
    ImageRGBA8 albedo(w, h);
    ImageR32F ao(w, h), baked(w, h);
    ImageRG32F material(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool background = rng.next_float() < 0.1f;
            position.at(x, y) = background ? glm::vec4(0.0f)
                                           : glm::vec4(rng.next_float() - 0.5f, rng.next_float() - 0.5f, -1.0f - rng.next_float(), 1.0f);
            normal.at(x, y) = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.3f));
            albedo.at(x, y) = glm::u8vec4(rng.next_u32() & 255, rng.next_u32() & 255, rng.next_u32() & 255, 255);
            emissive.at(x, y) = rng.next_float() < 0.2f ? glm::vec3(rng.next_float()) : glm::vec3(0.0f);
            ao.at(x, y) = rng.next_float();
            baked.at(x, y) = rng.next_float();
            // Metals and dielectrics, from a mirror (roughness 0, the clamp's case) to fully rough.
            material.at(x, y) = glm::vec2(rng.next_float() < 0.5f ? 1.0f : rng.next_float(), rng.next_float() < 0.1f ? 0.0f : rng.next_float());
        }
    if (w > 3) {
        position.at(1, 0) = glm::vec4(0.2f, 0.5f, -1.0f, 1.0f);  // exactly at the first light
        normal.at(2, 0) = glm::vec3(0.0f, 0.0f, 0.0f);           // a zero normal
        normal.at(3, 0) = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    }
    shaders::LightingUniforms u = lights_of_every_kind();
    u.ao_apply = ao_apply;
    if (metallic_roughness) u.brdf = shaders::BrdfModel::MetallicRoughness;
    // With AO, baked occlusion too: the lanes' minimum of the two must be the scalar one.
    const shaders::LightingImages g{position, normal, albedo, with_emissive ? &emissive : nullptr, with_ao ? &ao : nullptr,
                                    with_ao ? &baked : nullptr, metallic_roughness ? &material : nullptr};
    simd::with_lane_type(isa, [&]<class Float>() {
        shaders::lighting_block<Float>({0, w, 0, h / 2, 1}, g, u, out);
        shaders::lighting_block<Float>({0, w, h / 2, h, 1}, g, u, out);
    });

    const float* srgb = srgb8_to_linear_table();
    int differing = 0, lit = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec3 scalar(0.0f);
            if (position.at(x, y).w != 0.0f) {
                const glm::u8vec4 a = albedo.at(x, y);
                const shaders::LightingInputs in{glm::vec3(position.at(x, y)), normal.at(x, y), glm::vec3(srgb[a.r], srgb[a.g], srgb[a.b]),
                                                 with_emissive ? emissive.at(x, y) : glm::vec3(0.0f),
                                                 with_ao ? std::min(ao.at(x, y), baked.at(x, y)) : 1.0f,
                                                 metallic_roughness ? material.at(x, y).x : 0.0f, metallic_roughness ? material.at(x, y).y : 1.0f};
                scalar = shaders::lighting_fragment(in, u);
            }
            lit += scalar.r > 0.0f;
            if (std::memcmp(&scalar, &out.at(x, y), sizeof scalar) != 0 && ++differing <= 5)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): scalar " << scalar.r << " " << scalar.g << " " << scalar.b
                              << ", vectorised " << out.at(x, y).r << " " << out.at(x, y).g << " " << out.at(x, y).b;
        }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(lit, w * h / 2) << "most pixels should be lit, or the test checks little";
}

TEST(LightingWide, EqualsTheScalarShaderBitForBit) {
    for (simd::Isa isa : simd::available_isas()) {
        expect_same_as_scalar(53, 21, true, true, isa);
        expect_same_as_scalar(16, 3, false, true, isa);
        expect_same_as_scalar(7, 5, true, false, isa);
        expect_same_as_scalar(1, 1, false, false, isa);
        expect_same_as_scalar(53, 21, true, true, isa, shaders::AoApply::All);
        expect_same_as_scalar(7, 5, false, true, isa, shaders::AoApply::All);
        expect_same_as_scalar(53, 21, true, true, isa, shaders::AoApply::Ambient, true);
        expect_same_as_scalar(9, 4, false, false, isa, shaders::AoApply::All, true);
    }
}

// --ao-apply: Ambient darkens the ambient term only; All (the lecture's last step) darkens the
// whole result, emission included: (ambient x albedo + direct + emission) x AO.
TEST(LightingShader, AoApplyAllScalesTheWholeResult) {
    shaders::LightingUniforms u = lights_of_every_kind();
    const shaders::LightingInputs open{{0.1f, -0.1f, -1.5f}, glm::normalize(glm::vec3(0.1f, 0.3f, 1.0f)), {0.6f, 0.5f, 0.4f}, {0.2f, 0.1f, 0.0f}, 1.0f};
    shaders::LightingInputs occluded = open;
    occluded.ambient_occlusion = 0.375f;
    const glm::vec3 unoccluded = shaders::lighting_fragment(open, u);
    const glm::vec3 ambient_only = shaders::lighting_fragment(occluded, u);
    u.ao_apply = shaders::AoApply::All;
    EXPECT_EQ(shaders::lighting_fragment(open, u), unoccluded) << "AO = 1 darkens nothing in either mode";
    const glm::vec3 all = shaders::lighting_fragment(occluded, u);
    EXPECT_EQ(all, unoccluded * 0.375f);
    // Ambient mode removes 5/8 of the ambient term only: far less than 5/8 of everything.
    const glm::vec3 ambient_term = u.ambient * open.albedo;
    for (int c = 0; c < 3; ++c) {
        EXPECT_FLOAT_EQ(ambient_only[c], unoccluded[c] - 0.625f * ambient_term[c]) << c;
        EXPECT_LT(all[c], ambient_only[c]) << c;
    }
}

// Review fixes: a NaN that reaches the lighting stays NaN (the frame check must see it, not a
// black pixel), negative radiance still becomes 0, and an orthographic camera's view vector is
// +Z everywhere (so the specular highlight does not depend on where the pixel is).
TEST(LightingShader, NanStaysNanNegativeBecomesZero) {
    shaders::LightingUniforms u;
    u.ambient = glm::vec3(1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec3 c = shaders::lighting_fragment({{0, 0, -1}, {0, 0, 1}, {nan, 0.5f, -1.0f}, glm::vec3(0.0f), 1.0f}, u);
    EXPECT_TRUE(std::isnan(c.r));
    EXPECT_GT(c.g, 0.0f);
    EXPECT_EQ(c.b, 0.0f);
}

TEST(LightingShader, OrthographicViewVectorIsPlusZ) {
    shaders::LightingUniforms u;
    u.ambient = glm::vec3(0.0f);
    u.specular = 1.0f;
    shaders::ViewLight sun;
    sun.type = shaders::ViewLight::Type::Directional;
    sun.direction = {0.0f, 0.0f, -1.0f};
    u.lights = {sun};
    u.orthographic = true;
    const shaders::LightingInputs centre{{0, 0, -1}, {0, 0, 1}, glm::vec3(0.0f), glm::vec3(0.0f), 1.0f};
    const shaders::LightingInputs off_axis{{5, 3, -1}, {0, 0, 1}, glm::vec3(0.0f), glm::vec3(0.0f), 1.0f};
    // Light, normal and view all along +Z: the full specular peak, wherever the pixel is.
    EXPECT_EQ(shaders::lighting_fragment(centre, u), shaders::lighting_fragment(off_axis, u));
    u.orthographic = false;
    EXPECT_GT(shaders::lighting_fragment(centre, u).r, shaders::lighting_fragment(off_axis, u).r) << "perspective: the view vector is -P";
}

}  // namespace
}  // namespace tessera
