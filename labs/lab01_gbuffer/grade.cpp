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
    auto r = [&] { return rng.next_float() * 2.0f - 1.0f; };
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
        if (shaders::gbuffer_fragment(back, u).view_normal != glm::vec3(0, 0, 1)) return "single-sided: the normal must not be flipped";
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
        if (glm::length(out.albedo - glm::vec4(0.4f, 0.2f, 0.4f, 1.0f)) > 1e-5f)
            return format("albedo (%.3f, %.3f, %.3f), expected base colour x texture = (0.4, 0.2, 0.4)", out.albedo.x, out.albedo.y, out.albedo.z);
        if (glm::length(out.emissive - glm::vec3(1.0f, 0.5f, 2.0f)) > 1e-5f) return "emission is not emissive x emissive texture";
        return "";
    });

    // Golden images: the Cornell box's G-buffer through the student's shaders.
    const FrameResult frame = lab::cornell_gbuffer();
    g.compare(3, "Cornell box: view-space positions", lab::to_float_image(*frame.buffers.position), "position", 1e-4f, 0.002f);
    g.compare(2, "Cornell box: view-space normals", lab::to_float_image(*frame.buffers.normal), "normal", 1e-3f, 0.002f);
    g.compare(1, "Cornell box: albedo", lab::albedo_image(*frame.buffers.albedo), "albedo", 1.5f / 255.0f, 0.002f);
    return g.finish();
}
