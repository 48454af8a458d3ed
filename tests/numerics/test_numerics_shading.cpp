// Extreme cases of the screen-space stages: grazing-angle SSAO (9), degenerate normals (10),
// NaN vertices (11), lights (12), field of view, aspect and size (13), SSAO radius (14),
// blur across depth discontinuities (15), huge texture coordinates (17).
#include <glm/gtc/matrix_transform.hpp>

#include "numerics_helpers.hpp"
#include "shaders_cpp/blur.hpp"

namespace tessera::numerics {
namespace {

// 9. A plane seen at 89.9 degrees from its normal: nothing occludes it, so any occlusion
// SSAO finds is self-occlusion ("acne") from depth quantisation across a pixel.
double grazing_acne(float bias, float center_offset) {
    Scene s = view_space_scene();
    const float a = glm::radians(89.9f);
    // A floor 0.2 below the eye, tilted so the view direction meets it at 89.9 degrees.
    const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.2f, 0)), glm::radians(90.0f) - a, glm::vec3(1, 0, 0));
    add_mesh(s, {{-50, 0, 0}, {50, 0, 0}, {0, 0, -60}}, {}, {}, -1, world);
    RenderSettings r = settings(128, 128);
    r.ssao.bias = bias;
    r.ssao.center_offset = center_offset;
    r.ssao.radius = 0.1f;
    r.outputs = {"ssao"};
    const FrameResult f = render_frame(s, r);
    expect_sane(f);
    double occlusion = 0;
    int n = 0;
    for (int i = 0; i < 128 * 128; ++i)
        if (f.buffers.position->data()[i].w != 0.0f) {
            occlusion += 1.0 - f.buffers.ssao->data()[i];
            ++n;
        }
    EXPECT_GT(n, 500);
    return occlusion / n;
}

TEST(Extreme, C09_GrazingAngleSelfOcclusion) {
    std::string row;
    for (float bias : {0.0f, 0.0025f, 0.01f, 0.025f}) {
        const double plain = grazing_acne(bias, 0.0f), fixed = grazing_acne(bias, 1e-3f);
        row += "bias " + num(bias) + ": " + num(plain) + " -> " + num(fixed) + "; ";
        EXPECT_LE(fixed, plain + 1e-9);
    }
    for (float bias : {0.0f, 0.0025f}) {
        const double plain = grazing_acne(bias, 0.0f), fixed = grazing_acne(bias, 1e-3f);
        EXPECT_GT(plain, 0.01) << "with a small bias the grazing plane occludes itself";
        EXPECT_LT(fixed, 0.5 * plain) << "moving the centre toward the camera removes most of it";
    }
    figure("c09_grazing_mean_self_occlusion", row + "(plain -> centre moved 0.1 % toward the camera)");
}

// 10. Zero-length and NaN normals, and noise parallel to the normal: no NaN anywhere.
TEST(Extreme, C10_DegenerateNormals) {
    Scene s = view_space_scene();
    add_mesh(s, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}});
    add_mesh(s, {{-1, -1, -2.5f}, {0, -1, -2.5f}, {-0.5f, 0, -2.5f}});
    s.meshes[0].normals.assign(3, glm::vec3(0.0f));
    s.meshes[1].normals.assign(3, glm::vec3(NAN));
    const FrameResult f = render_frame(s, settings());
    expect_sane(f);
    EXPECT_GT(covered(f), 500);
    double worst = 0;
    for (int i = 0; i < 96 * 64; ++i)
        if (f.buffers.position->data()[i].w != 0.0f)
            worst = std::max(worst, std::fabs(glm::length(f.buffers.normal->data()[i]) - 1.0));
    EXPECT_LT(worst, 1e-6);
    figure("c10_degenerate_normals", "0 NaN; stored normals unit length within " + num(worst));
}

// 11. NaN and Inf vertex positions: their triangles are dropped, the rest renders.
TEST(Extreme, C11_NonFiniteVertices) {
    Scene s = view_space_scene();
    add_mesh(s, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}, {NAN, 0, -3}, {1, 0, -3}, {0, 1, -3}, {-1, 0, -2}, {INFINITY, 0, -2}, {0, 1, -2}});
    testing::internal::CaptureStderr();
    const FrameResult f = render_frame(s, settings());
    const std::string err = testing::internal::GetCapturedStderr();
    expect_sane(f);
    EXPECT_EQ(f.report.triangles.nonfinite, 2u);
    EXPECT_GT(covered(f), 500);
    EXPECT_NE(err.find("NaN or infinite"), std::string::npos) << err;
    figure("c11_nonfinite_vertices", std::to_string(f.report.triangles.nonfinite) + " of 3 triangles dropped with a warning; " +
                                         std::to_string(covered(f)) + " pixels of the third rendered");
}

// 12. A light touching the surface, and one of absurd intensity: finite output.
TEST(Extreme, C12_LightAtDistanceZeroAndHugeIntensity) {
    for (float intensity : {1.0f, 1e30f, 3e38f}) {
        Scene s = view_space_scene();
        add_mesh(s, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}});
        Light l;
        l.position = glm::vec3(0.0f, 0.0f, -3.0f);  // on the surface
        l.intensity = intensity;
        s.lights.push_back(l);
        const FrameResult f = render_frame(s, settings());
        expect_sane(f);
        float brightest = 0;
        for (const auto& c : f.buffers.lighting->texels()) brightest = std::max({brightest, c.r, c.g, c.b});
        EXPECT_TRUE(std::isfinite(brightest));
        figure("c12_light_on_surface_intensity_" + num(intensity), "max radiance " + num(brightest));
    }
}

// 13. Extreme fields of view, aspect ratios and a 1x1 framebuffer.
TEST(Extreme, C13_FieldOfViewAspectAndSize) {
    struct Case { float fov_deg; int w, h; };
    for (const Case c : {Case{0.01f, 64, 64}, Case{179.0f, 64, 64}, Case{60.0f, 1, 4096}, Case{60.0f, 4096, 1}, Case{60.0f, 1, 1}}) {
        Scene s = view_space_scene();
        s.cameras[0].yfov = glm::radians(c.fov_deg);
        add_mesh(s, {{-1e5f, -1e5f, -3}, {1e5f, -1e5f, -3}, {0, 1e5f, -3}});
        add_mesh(s, {{-0.001f, -0.001f, -2.9f}, {0.001f, -0.001f, -2.9f}, {0, 0.001f, -2.9f}});
        const FrameResult f = render_frame(s, settings(c.w, c.h));
        expect_sane(f);
        EXPECT_EQ(covered(f), c.w * c.h) << c.fov_deg << " " << c.w << "x" << c.h;
    }
    figure("c13_fov_aspect_size", "0.01 and 179 degrees, 1x4096, 4096x1, 1x1: all pixels covered, 0 NaN");
}

// 14. SSAO radius 1e-6 and 1e6 times the scene's size.
TEST(Extreme, C14_SsaoRadiusExtremes) {
    std::string row;
    for (float radius : {1e-6f, 1e6f}) {
        Scene s = view_space_scene();
        add_mesh(s, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}});
        add_mesh(s, {{-1, -1, -3}, {0, 1, -3}, {0, -1, -2}});  // a crease
        RenderSettings r = settings();
        r.ssao.radius = radius;
        const FrameResult f = render_frame(s, r);
        expect_sane(f);
        double mean = 0;
        for (float v : f.buffers.ssao->texels()) mean += v;
        row += "radius " + num(radius) + ": mean AO " + num(mean / (96 * 64)) + "; ";
    }
    figure("c14_ssao_radius", row);
}

// 15. Blur across a depth discontinuity: a near surface (AO 0.2) against a far one (AO 1).
// Leakage = the largest change the blur makes to a pixel's AO on either side.
TEST(Extreme, C15_BlurLeakageAcrossDepthEdges) {
    const int w = 32, h = 8;
    ImageR32F ao(w, h);
    ImageRGBA32F position(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool near_side = x < w / 2;
            ao.at(x, y) = near_side ? 0.2f : 1.0f;
            position.at(x, y) = glm::vec4(0.0f, 0.0f, near_side ? -1.0f : -5.0f, 1.0f);
        }
    double box = 0, bilateral = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            box = std::max(box, static_cast<double>(std::fabs(shaders::blur_box4(x, y, ao) - ao.at(x, y))));
            bilateral = std::max(bilateral, static_cast<double>(std::fabs(shaders::blur_bilateral4(x, y, ao, position, 0.05f) - ao.at(x, y))));
        }
    EXPECT_GT(box, 0.3);
    EXPECT_LT(bilateral, 1e-6);
    figure("c15_blur_leakage", "box4 " + num(box) + ", bilateral " + num(bilateral) + " (AO step 0.8 across a 4 m depth edge)");
}

// 17. Texture coordinates near 10^7: a checker seen through uv in [1e7, 1e7 + 4] must look
// as through [0, 4] (REPEAT), because each triangle's uv is rebased near zero first.
TEST(Extreme, C17_HugeTextureCoordinates) {
    auto render_with_offset = [](float offset) {
        Scene s = view_space_scene();
        Texture t;
        t.width = 2;
        t.height = 2;
        t.texels = {glm::vec4(1), glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1), glm::vec4(1)};
        t.sampler.mag_filter = Filter::Nearest;
        s.textures.push_back(t);
        Material m;
        m.base_color_texture = 0;
        s.materials.push_back(m);
        const std::vector<glm::vec3> p{{-2, -2, -3}, {2, -2, -3}, {2, 2, -3}, {-2, 2, -3}};
        const std::vector<glm::vec2> uv{{offset, offset}, {offset + 4, offset}, {offset + 4, offset + 4}, {offset, offset + 4}};
        add_mesh(s, p, {0, 1, 2, 0, 2, 3}, uv, 0);
        RenderSettings r = settings(128, 128);
        r.outputs = {"albedo"};
        return render_frame(s, r);
    };
    const FrameResult base = render_with_offset(0.0f), far = render_with_offset(1e7f);
    int differ = 0;
    for (std::size_t i = 0; i < base.buffers.albedo->texels().size(); ++i)
        differ += base.buffers.albedo->texels()[i] != far.buffers.albedo->texels()[i];
    EXPECT_EQ(differ, 0);
    figure("c17_uv_1e7_pixels_differing_from_uv_0", std::to_string(differ) + " of 16384");
}

}  // namespace
}  // namespace tessera::numerics
