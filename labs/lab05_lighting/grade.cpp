// Lab 5 grader: deferred lighting (Lambert + Blinn-Phong per light, ambient x AO, emission),
// with the AO on the ambient term (the default) or on the whole result (--ao-apply all).
#include <cmath>

#include <glm/geometric.hpp>

#include "../common/lab_inputs.hpp"
#include "pipeline/view_lights.hpp"
#include "shaders_cpp/lighting.hpp"

using namespace tessera;
using lab::format;
using shaders::ViewLight;

namespace {

constexpr float kPi = 3.14159265358979f;

shaders::LightingUniforms no_ambient(ViewLight light) {
    shaders::LightingUniforms u;
    u.lights = {light};
    u.ambient = glm::vec3(0.0f);
    u.specular = 0.0f;
    return u;
}

ViewLight sun(glm::vec3 shines_towards, float e) {
    ViewLight l;
    l.type = ViewLight::Type::Directional;
    l.direction = glm::normalize(shines_towards);
    l.intensity = glm::vec3(e);
    return l;
}

ViewLight point(glm::vec3 at, float intensity) {
    ViewLight l;
    l.type = ViewLight::Type::Point;
    l.position = at;
    l.intensity = glm::vec3(intensity);
    return l;
}

shaders::LightingInputs surface(float ao = 1.0f) {
    return {glm::vec3(0, 0, -2), glm::vec3(0, 0, 1), glm::vec3(0.5f), glm::vec3(0.0f), ao};
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab05_lighting", "deferred lighting: lights, ambient x AO, emission", argc, argv);

    g.check(2, "Lambert: a light straight on gives albedo / pi x irradiance", []() -> std::string {
        const glm::vec3 c = shaders::lighting_fragment(surface(), no_ambient(sun({0, 0, -1}, 2.0f)));
        const float want = 0.5f / kPi * 2.0f;
        return std::fabs(c.x - want) < 1e-4f ? "" : format("got %.4f, expected albedo / pi x E = %.4f", c.x, want);
    });
    g.check(2, "the cosine law: at 60 degrees, half the light", []() -> std::string {
        const float straight = shaders::lighting_fragment(surface(), no_ambient(sun({0, 0, -1}, 2.0f))).x;
        const float tilted = shaders::lighting_fragment(surface(), no_ambient(sun({std::sqrt(3.0f), 0, -1}, 2.0f))).x;
        if (std::fabs(tilted - 0.5f * straight) < 1e-4f) return "";
        const std::string evidence = format("at 60 degrees %.4f, straight on %.4f: should be half", tilted, straight);
        if (straight > 0.0f && std::fabs(tilted - straight) < 1e-4f)
            return lab::mistake("no-cosine", "the cosine law is missing: irradiance is not multiplied by n . l", evidence);
        return evidence;
    });
    g.check(1, "no light from behind the surface", []() -> std::string {
        const glm::vec3 c = shaders::lighting_fragment(surface(), no_ambient(sun({0, 0, 1}, 5.0f)));
        // Straight behind, l = -v: the half vector is 0 / 0, NaN unless the term is left out.
        if (std::isnan(c.x) || std::isnan(c.y) || std::isnan(c.z))
            return lab::mistake("light-from-behind", "a light from behind the surface is not left out",
                                "a light straight behind the surface gave NaN: there l = -v, so h = normalize(l + v) is 0 / 0; "
                                "where n . l <= 0 the light must add nothing");
        if (c != glm::vec3(0.0f)) return format("a light behind the surface gave (%.3f, %.3f, %.3f)", c.x, c.y, c.z);
        // Beside the ambient term, a light from behind must leave it alone: not subtract.
        shaders::LightingUniforms u = no_ambient(sun({0, 0, 1}, 5.0f));
        u.ambient = glm::vec3(0.4f);
        const float got = shaders::lighting_fragment(surface(), u).x;
        if (std::fabs(got - 0.2f) < 1e-5f) return "";
        return got < 0.2f ? lab::mistake("light-from-behind", "light from behind the surface subtracts: n . l < 0 must add nothing",
                                         format("ambient 0.4 x albedo 0.5 = 0.2, but with a light behind the surface %.4f", got))
                          : format("ambient 0.4 x albedo 0.5 = 0.2, but with a light behind the surface %.4f", got);
    });
    g.check(2, "point lights fall off with the inverse square of the distance", []() -> std::string {
        const float near = shaders::lighting_fragment(surface(), no_ambient(point({0, 0, -1}, 1.0f))).x;
        const float far = shaders::lighting_fragment(surface(), no_ambient(point({0, 0, 0}, 1.0f))).x;
        if (!(near > 0.0f)) return "a point light 1 m in front of the surface lights nothing";
        if (std::fabs(far / near - 0.25f) < 1e-3f) return "";
        const std::string evidence = format("twice as far gives %.3f of the light; expected 1/4", far / near);
        if (std::fabs(far / near - 0.5f) < 1e-3f)
            return lab::mistake("no-inverse-square", "a point light falls off with 1/d, not 1/d^2", evidence);
        return evidence;
    });
    g.check(2, "AO darkens the ambient term, and only the ambient term", []() -> std::string {
        shaders::LightingUniforms u = no_ambient(sun({0, 0, -1}, 2.0f));
        u.ambient = glm::vec3(0.4f);
        const float open = shaders::lighting_fragment(surface(1.0f), u).x, half = shaders::lighting_fragment(surface(0.5f), u).x;
        const float direct = shaders::lighting_fragment(surface(1.0f), no_ambient(sun({0, 0, -1}, 2.0f))).x;
        if (std::fabs(open - (direct + 0.4f * 0.5f)) > 1e-4f) return format("with ambient 0.4: %.4f, expected direct + ambient x albedo x AO = %.4f", open, direct + 0.2f);
        if (std::fabs(open - half - 0.4f * 0.5f * 0.5f) < 1e-4f) return "";
        if (std::fabs(half - 0.5f * open) < 1e-4f)
            return lab::mistake("ao-on-direct", "under AoApply::Ambient the AO darkens the direct light too",
                                format("AO 0.5 halves everything (%.4f -> %.4f): AO is occluded ambient light, so only ambient x albedo "
                                       "darkens; the whole result only under AoApply::All", open, half));
        return "halving AO should remove half the ambient term and nothing else";
    });
    g.check(2, "--ao-apply all: AO multiplies the whole result, the lecture's last step", []() -> std::string {
        shaders::LightingUniforms u = no_ambient(sun({0, 0, -1}, 2.0f));
        u.ambient = glm::vec3(0.4f);
        u.ao_apply = shaders::AoApply::All;
        shaders::LightingInputs in = surface(1.0f);
        in.emissive = glm::vec3(0.25f);
        const float open = shaders::lighting_fragment(in, u).x;
        in.ambient_occlusion = 0.5f;
        const float half = shaders::lighting_fragment(in, u).x;
        if (!(open > 0.4f * 0.5f + 0.25f)) return format("AO 1 gave %.4f: the direct light, ambient or emission is missing", open);
        return std::fabs(half - 0.5f * open) < 1e-5f
                   ? ""
                   : format("AO 0.5 gave %.4f, AO 1 gave %.4f: the whole result (direct, ambient and emission) should halve", half, open);
    });
    g.check(1, "emission is added", []() -> std::string {
        shaders::LightingInputs in = surface();
        in.emissive = glm::vec3(3.0f, 2.0f, 1.0f);
        shaders::LightingUniforms dark;  // no lights, no ambient term
        dark.ambient = glm::vec3(0.0f);
        const glm::vec3 c = shaders::lighting_fragment(in, dark);
        if (c == in.emissive) return "";
        if (c == glm::vec3(0.0f))
            return lab::mistake("emission-missing", "the emission is not added", "an emissive surface (3, 2, 1) with no light on it is black");
        return "an emissive surface with no light on it should show its emission";
    });
    g.check(1, "a spot light lights inside its cone and not outside", []() -> std::string {
        ViewLight l = point({0, 0, 0}, 1.0f);
        l.type = ViewLight::Type::Spot;
        l.direction = glm::vec3(0, 0, -1);
        l.cos_inner = std::cos(0.2f), l.cos_outer = std::cos(0.3f);
        const float inside = shaders::lighting_fragment(surface(), no_ambient(l)).x;
        l.direction = glm::normalize(glm::vec3(1, 0, -1));  // 45 degrees away
        const float outside = shaders::lighting_fragment(surface(), no_ambient(l)).x;
        const float plain = shaders::lighting_fragment(surface(), no_ambient(point({0, 0, 0}, 1.0f))).x;
        if (std::fabs(inside - plain) > 1e-5f) return "inside the inner cone a spot light should act as a point light";
        return outside == 0.0f ? "" : "45 degrees off a 0.3 rad cone, the spot light still lights the surface";
    });
    g.check(1, "nothing beyond a light's range", []() -> std::string {
        ViewLight l = point({0, 0, 0}, 1.0f);
        l.range = 1.5f;
        return shaders::lighting_fragment(surface(), no_ambient(l)) == glm::vec3(0.0f) ? "" : "a light with range 1.5 m lights a surface 2 m away";
    });
    g.check(1, "Blinn-Phong: the highlight at the mirror direction", []() -> std::string {
        shaders::LightingUniforms u = no_ambient(sun({0, 0, -1}, 1.0f));
        u.specular = 0.04f;
        shaders::LightingInputs in = surface();
        in.view_position = glm::vec3(0, 0, -2);  // the eye straight above: h = n
        in.albedo = glm::vec3(0.0f);
        const float want = 0.04f * (32.0f + 8.0f) / (8.0f * kPi);
        const float got = shaders::lighting_fragment(in, u).x;
        if (std::fabs(got - want) < 1e-4f) return "";
        const std::string evidence = format("specular peak %.5f, expected s (n+8)/(8 pi) = %.5f", got, want);
        if (std::fabs(got - 0.04f) < 1e-5f)
            return lab::mistake("specular-not-normalised", "the Blinn-Phong lobe is not energy-normalised",
                                evidence + ": without (n+8)/(8 pi) a sharper highlight reflects less light in all, not the same");
        return evidence;
    });
    g.check(1, "an absurdly bright light gives a finite colour", []() -> std::string {
        const glm::vec3 c = shaders::lighting_fragment(surface(), no_ambient(point({0, 0, -1.9999f}, 3e38f)));
        return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) ? "" : "Inf or NaN reached the output";
    });

    // Golden image: the Cornell box lit by its light, from the reference G-buffer and AO.
    const ImageRGBA32F position = lab::to_rgba32f(g.input("position", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.position); }));
    const ImageRGB32F normal = lab::to_rgb32f(g.input("normal", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.normal); }));
    const ImageRGBA32F albedo = lab::to_rgba32f(g.input("albedo", [&] { return lab::albedo_image(*lab::cornell_gbuffer().buffers.albedo); }));
    const ImageR32F ao = lab::to_r32f(g.input("ao", [] {
        RenderSettings s = lab::cornell_settings();
        s.outputs = {"ssao_blur"};
        return lab::to_float_image(*render_frame(make_cornell_box(), s).buffers.ssao_blur);
    }));
    const Scene cornell = make_cornell_box();
    const FrameCamera cam = resolve_camera(cornell, lab::cornell_settings());
    shaders::LightingUniforms u;
    u.ambient = glm::vec3(0.5f);
    for (const Light& l : cornell.lights) u.lights.push_back(to_view_light(l, cam.view_d));
    ImageRGB32F lit(position.width(), position.height(), glm::vec3(0.0f));
    for (int y = 0; y < lit.height(); ++y)
        for (int x = 0; x < lit.width(); ++x) {
            if (position.at(x, y).w == 0.0f) continue;
            // The albedo image holds sRGB-encoded values; the shader wants linear ones.
            glm::vec3 a(albedo.at(x, y));
            for (int c = 0; c < 3; ++c) a[c] = a[c] <= 0.04045f ? a[c] / 12.92f : std::pow((a[c] + 0.055f) / 1.055f, 2.4f);
            lit.at(x, y) = shaders::lighting_fragment({glm::vec3(position.at(x, y)), normal.at(x, y), a, glm::vec3(0.0f), ao.at(x, y)}, u);
        }
    g.compare(3, "Cornell box: lighting equals the reference", lab::to_float_image(lit), "lighting", 1e-3f, 0.002f);
    return g.finish();
}
