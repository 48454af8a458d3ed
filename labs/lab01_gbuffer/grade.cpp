// Lab 1 grader: the geometry pass's vertex and fragment shaders.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "../common/lab_inputs.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/gbuffer.hpp"

using namespace tessera;
using lab::format;

namespace {

glm::mat4 some_model_view(Pcg32& rng) {
    auto r = [&] { return 2.0f * (rng.next_float() - 0.5f); };  // in [-1, 1)
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(r(), r(), r() - 3.0f));
    m = glm::rotate(m, 3.0f * r(), glm::normalize(glm::vec3(r(), r(), r()) + glm::vec3(0.01f)));
    return glm::scale(m, glm::vec3(0.5f + rng.next_float(), 0.2f + 2.0f * rng.next_float(), 0.5f + rng.next_float()));
}

shaders::GBufferUniforms uniforms(const glm::mat4& mv) {
    shaders::GBufferUniforms u;
    u.model_view = mv;
    u.normal_matrix = glm::transpose(glm::inverse(glm::mat3(mv)));
    u.projection = glm::perspective(0.8f, 1.5f, 0.1f, 100.0f);
    return u;
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab01_gbuffer", "the G-buffer: vertex and fragment shaders", argc, argv);
    Pcg32 rng(11);

    g.check(2, "the vertex shader outputs the view-space position", [&]() -> std::string {
        for (int i = 0; i < 200; ++i) {
            const glm::mat4 mv = some_model_view(rng);
            const glm::vec3 p(rng.next_float(), rng.next_float(), rng.next_float());
            const auto out = shaders::gbuffer_vertex({p, glm::vec3(0, 0, 1), glm::vec2(0)}, uniforms(mv));
            const glm::vec3 want(mv * glm::vec4(p, 1.0f));
            const glm::vec3 clip(uniforms(mv).projection * glm::vec4(want, 1.0f));
            if (glm::length(out.varyings.view_position - want) > 1e-4f * (1.0f + glm::length(want)) &&
                glm::length(out.varyings.view_position - clip) < 1e-4f * (1.0f + glm::length(clip)))
                return lab::mistake("clip-as-view-position", "the G-buffer gets the clip-space position, not the view-space one",
                                    "view_position is projection * model_view * p: SSAO and lighting work in view space, before "
                                    "the projection");
            if (glm::length(out.varyings.view_position - want) > 1e-4f * (1.0f + glm::length(want)))
                return format("vertex (%.2f, %.2f, %.2f): view_position is (%.3f, %.3f, %.3f), expected model_view * p = (%.3f, %.3f, %.3f)",
                              p.x, p.y, p.z, out.varyings.view_position.x, out.varyings.view_position.y,
                              out.varyings.view_position.z, want.x, want.y, want.z);
        }
        return "";
    });
    g.check(1, "clip position = projection * model_view * p", [&]() -> std::string {
        const glm::mat4 mv = some_model_view(rng);
        const auto u = uniforms(mv);
        const glm::vec3 p(0.3f, -0.2f, 0.1f);
        const auto out = shaders::gbuffer_vertex({p, glm::vec3(0, 0, 1), glm::vec2(0)}, u);
        const glm::vec4 want = u.projection * mv * glm::vec4(p, 1.0f);
        return glm::length(out.clip_position - want) < 1e-4f * (1.0f + glm::length(want)) ? "" : "clip_position is not projection * model_view * p";
    });
    g.check(3, "normals stay perpendicular to the surface under non-uniform scale", [&]() -> std::string {
        for (int i = 0; i < 200; ++i) {
            const glm::mat4 mv = some_model_view(rng);
            // A surface through the origin with normal n, and a tangent t in it.
            const glm::vec3 n = glm::normalize(glm::vec3(rng.next_float() - 0.5f, rng.next_float() - 0.5f, 1.0f));
            const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.9f, 0.1f)));
            const auto out = shaders::gbuffer_vertex({glm::vec3(0), n, glm::vec2(0)}, uniforms(mv));
            const glm::vec3 tv = glm::mat3(mv) * t;
            const float len = glm::length(out.varyings.view_normal);
            if (!(len > 1e-6f)) return "the view-space normal is zero";
            const float c = std::fabs(glm::dot(out.varyings.view_normal / len, glm::normalize(tv)));
            const float c_mv = std::fabs(glm::dot(glm::normalize(out.varyings.view_normal), glm::normalize(glm::mat3(mv) * n)));
            if (c > 1e-3f && c_mv > 0.9999f)
                return lab::mistake("normal-by-model-view", "normals are transformed by the model-view matrix, not its inverse transpose",
                                    format("under a non-uniform scale the normal then makes cos = %.3f with a tangent of its own surface; "
                                           "u.normal_matrix keeps it perpendicular", c));
            if (c > 1e-3f)
                return format("after model_view the normal makes cos = %.3f with a tangent of its own surface; it should be 0 "
                              "(transform normals by the inverse transpose, u.normal_matrix)", c);
        }
        return "";
    });
    g.check(1, "texture coordinates pass through", [&]() -> std::string {
        const auto out = shaders::gbuffer_vertex({glm::vec3(0), glm::vec3(0, 0, 1), glm::vec2(0.25f, 0.75f)}, uniforms(glm::mat4(1.0f)));
        return out.varyings.uv == glm::vec2(0.25f, 0.75f) ? "" : format("uv (0.25, 0.75) came out as (%g, %g)", out.varyings.uv.x, out.varyings.uv.y);
    });
    g.check(1, "the fragment shader writes the interpolated view-space position", [&]() -> std::string {
        shaders::GBufferFragmentInput in{{glm::vec3(1, 2, -3), glm::vec3(0, 0, 1), glm::vec2(0)}, true};
        const auto out = shaders::gbuffer_fragment(in, uniforms(glm::mat4(1.0f)));
        return out.view_position == glm::vec3(1, 2, -3) ? "" : "view_position is not the interpolated varying";
    });
    g.check(2, "normals are renormalised after interpolation", [&]() -> std::string {
        for (int i = 0; i < 100; ++i) {
            const glm::vec3 n(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() + 0.1f);
            shaders::GBufferFragmentInput in{{glm::vec3(0, 0, -1), n * 0.37f, glm::vec2(0)}, true};
            const auto out = shaders::gbuffer_fragment(in, uniforms(glm::mat4(1.0f)));
            if (std::fabs(glm::length(out.view_normal) - 1.0f) > 1e-4f && glm::length(out.view_normal - n * 0.37f) < 1e-6f)
                return lab::mistake("not-renormalised", "the interpolated normal is stored as it comes, not renormalised",
                                    format("a normal of length %.3f is stored with that length: interpolation shortens unit normals, "
                                           "and lighting's n . l shrinks with them", glm::length(n * 0.37f)));
            if (std::fabs(glm::length(out.view_normal) - 1.0f) > 1e-4f)
                return format("an interpolated normal of length %.3f came out with length %.3f, not 1", glm::length(n * 0.37f),
                              glm::length(out.view_normal));
            if (glm::dot(out.view_normal, glm::normalize(n)) < 0.9999f) return "the renormalised normal changed direction";
        }
        return "";
    });
    g.check(1, "a zero or NaN normal falls back to (0, 0, 1)", [&]() -> std::string {
        for (const glm::vec3 bad : {glm::vec3(0.0f), glm::vec3(NAN, 0.0f, 1.0f)}) {
            shaders::GBufferFragmentInput in{{glm::vec3(0, 0, -1), bad, glm::vec2(0)}, true};
            const auto out = shaders::gbuffer_fragment(in, uniforms(glm::mat4(1.0f)));
            const bool nan_out = std::isnan(out.view_normal.x) || std::isnan(out.view_normal.y) || std::isnan(out.view_normal.z);
            if (nan_out)
                return lab::mistake("no-normal-fallback", "a zero or NaN normal is normalised into NaN",
                                    format("normal (%g, %g, %g) gave NaN, which spreads to SSAO and lighting: store (0, 0, 1) instead",
                                           bad.x, bad.y, bad.z));
            if (!(out.view_normal == glm::vec3(0, 0, 1)))
                return format("normal (%g, %g, %g) gave (%g, %g, %g)", bad.x, bad.y, bad.z, out.view_normal.x, out.view_normal.y,
                              out.view_normal.z);
        }
        return "";
    });
    g.check(1, "a double-sided material seen from behind flips its normal", [&]() -> std::string {
        auto u = uniforms(glm::mat4(1.0f));
        shaders::GBufferFragmentInput back{{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec2(0)}, false};
        u.double_sided = true;
        if (shaders::gbuffer_fragment(back, u).view_normal != glm::vec3(0, 0, -1)) return "double-sided back face: the normal should be flipped";
        u.double_sided = false;
        if (shaders::gbuffer_fragment(back, u).view_normal != glm::vec3(0, 0, 1))
            return lab::mistake("flip-single-sided", "single-sided back faces are flipped too",
                                "a single-sided material's back face keeps its normal (glTF 2.0, 3.9.5: only doubleSided flips it); "
                                "culling normally removes such faces, but with --no-cull they would light as front faces");
        return "";
    });
    g.check(1, "albedo and emission are multiplied by their textures", [&]() -> std::string {
        Texture tex;
        tex.width = tex.height = 1;
        tex.texels = {glm::vec4(0.5f, 0.25f, 1.0f, 1.0f)};
        auto u = uniforms(glm::mat4(1.0f));
        u.base_color = glm::vec4(0.8f, 0.8f, 0.4f, 1.0f);
        u.base_color_texture = &tex;
        u.emissive = glm::vec3(2.0f);
        u.emissive_texture = &tex;
        const auto out = shaders::gbuffer_fragment({{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec2(0.5f)}, true}, u);
        if (glm::length(out.albedo - u.base_color) < 1e-5f)
            return lab::mistake("texture-ignored", "the base colour texture is not used",
                                "albedo is the base colour factor alone: glTF's base colour is the factor times the texture's sample");
        if (glm::length(out.albedo - glm::vec4(0.4f, 0.2f, 0.4f, 1.0f)) > 1e-5f)
            return format("albedo (%.3f, %.3f, %.3f), expected base colour x texture = (0.4, 0.2, 0.4)", out.albedo.x, out.albedo.y, out.albedo.z);
        if (glm::length(out.emissive - glm::vec3(1.0f, 0.5f, 2.0f)) > 1e-5f) return "emission is not emissive x emissive texture";
        return "";
    });

    g.check(1, "COLOR_0 passes through and multiplies the base colour; baked occlusion follows its strength", [&]() -> std::string {
        auto u = uniforms(glm::mat4(1.0f));
        const glm::vec4 colour(1.0f, 0.5f, 0.25f, 0.5f);
        if (shaders::gbuffer_vertex({glm::vec3(0.0f), glm::vec3(0, 0, 1), glm::vec2(0.0f), colour}, u).varyings.color0 != colour)
            return "the vertex shader does not pass COLOR_0 (in.color0) through";
        Texture occ;
        occ.width = occ.height = 1;
        occ.texels = {glm::vec4(0.2f, 0.9f, 0.9f, 1.0f)};
        u.base_color = glm::vec4(0.8f, 0.8f, 0.4f, 1.0f);
        u.occlusion_texture = &occ;
        u.occlusion_strength = 0.5f;
        shaders::GBufferVaryings v{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec2(0.5f), colour};
        const auto out = shaders::gbuffer_fragment({v, true}, u);
        if (glm::length(out.albedo - u.base_color * colour) > 1e-5f)
            return format("albedo (%.3f, %.3f, %.3f, %.3f), expected base colour x COLOR_0 = (0.8, 0.4, 0.1, 0.5)", out.albedo.x, out.albedo.y,
                          out.albedo.z, out.albedo.w);
        if (std::fabs(out.occlusion - 0.6f) > 1e-5f)
            return format("occlusion %.3f from a texel of 0.2 at strength 0.5, expected 0.6 (1 + strength (R - 1))", out.occlusion);
        return "";
    });

    // Golden images: the Cornell box's G-buffer through the student's shaders, on the fragments
    // the reference rasterized (expected/fragments.exr), so lab 6's rules play no part here.
    const lab::FloatImage fragments = g.input("fragments", [] { return lab::cornell_fragments(); });
    const Scene cornell = make_cornell_box();
    const FrameCamera cam = resolve_camera(cornell, lab::cornell_settings());
    ImageRGBA32F position(fragments.width, fragments.height, glm::vec4(0.0f)), albedo(fragments.width, fragments.height, glm::vec4(0.0f));
    ImageRGB32F normal(fragments.width, fragments.height, glm::vec3(0.0f));
    for (int y = 0; y < fragments.height; ++y)
        for (int x = 0; x < fragments.width; ++x) {
            if (fragments.at(x, y, 0) == 0.0f) continue;  // nothing drawn there
            const MeshInstance& inst = cornell.instances[static_cast<std::size_t>(fragments.at(x, y, 0)) - 1];
            const Mesh& mesh = cornell.meshes[static_cast<std::size_t>(inst.mesh)];
            const shaders::GBufferUniforms u = gbuffer_draw_uniforms(cornell, lab::cornell_settings(), cam, inst, shaders::BrdfModel::BlinnPhong);
            // The student's vertex shader at the three corners, interpolated as the rasterizer does.
            float corners[3 * 8];
            for (int k = 0; k < 3; ++k) {
                const auto v = static_cast<std::size_t>(fragments.at(x, y, 1 + k));
                const shaders::GBufferVaryings o = shaders::gbuffer_vertex({mesh.positions[v], mesh.normals[v], glm::vec2(0.0f)}, u).varyings;
                const float packed[8] = {o.view_position.x, o.view_position.y, o.view_position.z, o.view_normal.x, o.view_normal.y, o.view_normal.z, o.uv.x, o.uv.y};
                std::copy(packed, packed + 8, corners + 8 * k);
            }
            const auto at = [&](std::size_t c) {
                return raster::interpolate_varying(fragments.at(x, y, 4), fragments.at(x, y, 5), fragments.at(x, y, 6), corners, 8, c);
            };
            const shaders::GBufferFragmentInput in{{{at(0), at(1), at(2)}, {at(3), at(4), at(5)}, {at(6), at(7)}}, fragments.at(x, y, 7) != 0.0f};
            const shaders::GBufferFragmentOutput o = shaders::gbuffer_fragment(in, u);
            position.at(x, y) = glm::vec4(o.view_position, 1.0f);
            normal.at(x, y) = o.view_normal;
            albedo.at(x, y) = o.albedo;
        }
    g.compare(3, "Cornell box: view-space positions", lab::to_float_image(position), "position", 1e-4f, 0.002f);
    g.compare(2, "Cornell box: view-space normals", lab::to_float_image(normal), "normal", 1e-3f, 0.002f);
    g.compare(1, "Cornell box: albedo", lab::to_float_image(albedo), "albedo", 1e-4f, 0.002f);
    return g.finish();
}
