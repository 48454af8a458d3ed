// Lab 8 grader: the texture unit. Bilinear filtering, the level of detail from the UV
// derivatives, nearest-level and trilinear mip-mapping, anisotropic probes; then the textured
// plane to the horizon against the reference's lookups.
#include <cmath>
#include <limits>

#include "../common/grader.hpp"
#include "core/rng.hpp"
#include "reference/camera_ray.hpp"
#include "reference/ray_scene.hpp"
#include "pipeline/renderer.hpp"
#include "scene/mip_chain.hpp"
#include "scene/textured_plane.hpp"
#include "shaders_cpp/texture.hpp"

using namespace tessera;
using lab::format;

namespace {

// W x 1 texels of grey values (0, 1/W, 2/W, ...), so a lookup's value says which texels it read.
Texture ramp(int w) {
    Texture t;
    t.width = w, t.height = 1;
    for (int i = 0; i < w; ++i) t.texels.emplace_back(glm::vec4(glm::vec3(static_cast<float>(i) / static_cast<float>(w)), 1.0f));
    return t;
}

// 256 x 256, level k of its chain the constant k / 10: a lookup's value says which levels it
// read and in what blend.
Texture level_coded() {
    Texture t;
    t.width = t.height = 256;
    t.texels.assign(256 * 256, glm::vec4(0.0f));
    for (int k = 1, n = 128; n >= 1; ++k, n /= 2)
        t.mips.push_back({n, n, std::vector<glm::vec4>(static_cast<std::size_t>(n * n), glm::vec4(0.1f * static_cast<float>(k)))});
    return t;
}

Texture random_texture(int size) {
    Texture t;
    t.width = t.height = size;
    Pcg32 rng(17);
    for (int i = 0; i < size * size; ++i) t.texels.emplace_back(rng.next_float(), rng.next_float(), rng.next_float(), 1.0f);
    build_mip_chain(t);
    return t;
}

// Isotropic derivatives for which a 256-texel texture has level of detail `lambda`.
glm::vec2 iso(float lambda) { return {std::exp2(lambda) / 256.0f, 0.0f}; }
glm::vec2 iso_y(float lambda) { return {0.0f, std::exp2(lambda) / 256.0f}; }

float grey(const Texture& t, const Sampler& s, float lambda) { return shaders::texture_grad({&t, s}, {0.3f, 0.6f}, iso(lambda), iso_y(lambda)).x; }

// The plane to the horizon at 160x90: per pixel its UV and UV derivatives (central differences
// of the ray-traced UV, a quarter pixel either side) and whether anything is there.
constexpr int kW = 160, kH = 90;
lab::FloatImage plane_footprints() {
    const Scene scene = make_textured_plane();
    RenderSettings s;
    s.width = kW, s.height = kH;
    const reference::RayScene rays(scene);
    const reference::CameraRays camera(resolve_camera(scene, s), kW, kH);
    auto uv_at = [&](float px, float py, bool& hit) {
        const reference::CameraRay r = camera.at(px, py);
        const reference::RayHit h = rays.intersect(r.origin, r.direction, r.tnear, std::numeric_limits<float>::infinity());
        hit = hit && h.hit;
        return h.uv;
    };
    lab::FloatImage f{kW, kH, 7, std::vector<float>(static_cast<std::size_t>(kW * kH * 7), 0.0f)};
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const float cx = static_cast<float>(x) + 0.5f, cy = static_cast<float>(y) + 0.5f;
            bool hit = true;
            const glm::vec2 uv = uv_at(cx, cy, hit);
            const glm::vec2 dx = (uv_at(cx + 0.25f, cy, hit) - uv_at(cx - 0.25f, cy, hit)) * 2.0f;
            const glm::vec2 dy = (uv_at(cx, cy + 0.25f, hit) - uv_at(cx, cy - 0.25f, hit)) * 2.0f;
            if (!hit) continue;
            const float v[7] = {uv.x, uv.y, dx.x, dx.y, dy.x, dy.y, 1.0f};
            for (int c = 0; c < 7; ++c) f.data[f.index(x, y, c)] = v[c];
        }
    return f;
}

// The student's texture unit over those footprints, with the plane's texture and a sampler.
lab::FloatImage filtered_plane(const lab::FloatImage& in, const Sampler& s) {
    const Scene scene = make_textured_plane();
    const shaders::TextureBinding t(&scene.textures[0], s);
    lab::FloatImage out{in.width, in.height, 3, std::vector<float>(static_cast<std::size_t>(in.width * in.height * 3), 0.0f)};
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            if (in.at(x, y, 6) == 0.0f) continue;
            const glm::vec4 c = shaders::texture_grad(t, {in.at(x, y, 0), in.at(x, y, 1)}, {in.at(x, y, 2), in.at(x, y, 3)},
                                                      {in.at(x, y, 4), in.at(x, y, 5)});
            for (int k = 0; k < 3; ++k) out.data[out.index(x, y, k)] = c[k];
        }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab08_texture", "texture filtering and mip-mapping", argc, argv);

    g.check(2, "bilinear filtering weights the four texels around the point by their centres", []() -> std::string {
        const Texture t = ramp(4);
        Sampler s;
        auto at = [&](float u) { return shaders::sample_level(t, s, 0, {u / 4.0f, 0.5f}, Filter::Linear).x; };
        if (std::fabs(at(1.5f) - 0.375f) < 1e-5f && std::fabs(at(1.0f) - 0.25f) < 1e-5f)
            return lab::mistake("bilinear-no-half-texel", "texel i is weighted as if its centre were at i, not i + 1/2",
                                "at the centre of texel 1 (u = 1.5 / 4) bilinear gives 0.375, half of texels 1 and 2, instead of "
                                "texel 1's own 0.25: subtract half a texel before taking the floor and the fraction");
        const struct { float u, want; } cases[] = {{1.5f, 0.25f}, {2.0f, 0.375f}, {1.8f, 0.325f}, {2.5f, 0.5f}};
        for (const auto& c : cases)
            if (std::fabs(at(c.u) - c.want) > 1e-5f)
                return format("4 texels of 0, 0.25, 0.5, 0.75: bilinear at u = %.1f / 4 gives %.4f, expected %.4f", c.u, at(c.u), c.want);
        return "";
    });
    g.check(1, "bilinear filtering follows the wrap mode at the texture's edges", []() -> std::string {
        Texture t = ramp(4);
        Sampler s;
        const float repeat = shaders::sample_level(t, s, 0, {0.0f, 0.5f}, Filter::Linear).x;
        s.wrap_s = Wrap::ClampToEdge;
        const float clamp = shaders::sample_level(t, s, 0, {0.0f, 0.5f}, Filter::Linear).x;
        if (std::fabs(repeat - 0.375f) > 1e-5f)
            return format("REPEAT at u = 0: %.4f, expected 0.375 (half the last texel, 0.75, and half the first, 0)", repeat);
        if (std::fabs(clamp) > 1e-5f) return format("CLAMP_TO_EDGE at u = 0: %.4f, expected 0 (the first texel)", clamp);
        return "";
    });
    g.check(2, "the level of detail is log2 of the texels a pixel spans along its longer axis", []() -> std::string {
        const Texture t = level_coded();
        const Sampler s;
        const float lod = shaders::footprint(t, s, {4.0f / 256, 0}, {0, 1.0f / 256}).lod;
        if (std::fabs(lod - std::log2(4.0f / 256)) < 1e-3f)
            return lab::mistake("lod-in-uv", "the footprint is measured in UV units, not in texels",
                                format("4 texels by 1 of a 256-texel texture gives lambda %.3f = log2(4 / 256), expected 2: "
                                       "multiply the derivatives by the texture's size", lod));
        if (std::fabs(lod) < 1e-3f)
            return lab::mistake("lod-shorter-axis", "the level follows the footprint's shorter axis",
                                "4 texels by 1 gives lambda 0 = log2(1), expected 2: the longer axis decides (OpenGL 4.6, eq. 8.7), "
                                "or the long direction aliases");
        const struct { glm::vec2 dx, dy; float want; const char* what; } cases[] = {
            {{4.0f / 256, 0}, {0, 1.0f / 256}, 2.0f, "4 texels by 1"},
            {{0, 1.0f / 256}, {0, 8.0f / 256}, 3.0f, "1 texel by 8"},
            {{3.0f / 256, 4.0f / 256}, {0, 1.0f / 256}, std::log2(5.0f), "a diagonal of 5 texels"}};
        for (const auto& c : cases) {
            const shaders::Footprint f = shaders::footprint(t, s, c.dx, c.dy);
            if (std::fabs(f.lod - c.want) > 1e-4f || std::fabs(f.base_lod - c.want) > 1e-4f)
                return format("%s: lambda %.4f (base_lod %.4f), expected %.4f", c.what, f.lod, f.base_lod, c.want);
        }
        return "";
    });
    g.check(2, "a magnified texture is level 0 through the magnification filter", []() -> std::string {
        const Texture t = random_texture(4);
        Sampler s;
        s.mag_filter = Filter::Nearest;
        const glm::vec4 got = shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {0.01f, 0}, {0, 0.01f});
        if (got != t.texels[2 * 4 + 1]) return "a 4x4 texture magnified with NEAREST at uv (0.3, 0.6): not texel (1, 2)";
        // LINEAR magnification with NEAREST_MIPMAP_*: the switch-over is at lambda = 0.5 (OpenGL 4.6, 8.15).
        s.mag_filter = Filter::Linear, s.min_filter = Filter::Nearest, s.mipmap = MipmapMode::Nearest;
        const float d = std::exp2(0.3f) / 4.0f;
        const glm::vec4 at03 = shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {d, 0}, {0, d});
        if (glm::length(at03 - shaders::sample_level(t, s, 0, {0.3f, 0.6f}, Filter::Linear)) > 1e-5f)
            return "lambda 0.3 with magFilter LINEAR and minFilter NEAREST_MIPMAP_NEAREST: expected the LINEAR magnification (c = 0.5)";
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const glm::vec4 v = shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {nan, nan}, {nan, nan});
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(v[c])) return "NaN derivatives give a non-finite colour: treat a NaN lambda as magnification";
        return "";
    });
    g.check(2, "NEAREST_MIPMAP_*: the level nearest lambda", []() -> std::string {
        const Texture t = level_coded();
        Sampler s;
        s.mipmap = MipmapMode::Nearest;
        const float at24 = grey(t, s, 2.4f), at26 = grey(t, s, 2.6f);
        if (std::fabs(at26 - 0.2f) < 1e-5f && std::fabs(at24 - 0.2f) < 1e-5f)
            return lab::mistake("mip-level-floor", "lambda is truncated to a level instead of rounded",
                                "lambda 2.6 reads level 2, expected level 3, the nearest (OpenGL 4.6, eq. 8.10: ceil(lambda + 1/2) - 1)");
        if (std::fabs(at24 - 0.2f) > 1e-5f || std::fabs(at26 - 0.3f) > 1e-5f)
            return format("lambda 2.4 reads %.3f, 2.6 reads %.3f; level k of the test texture is k / 10: expected 0.2 and 0.3", at24, at26);
        return "";
    });
    g.check(3, "trilinear: the two levels around lambda, blended by its fraction", []() -> std::string {
        const Texture t = level_coded();
        const Sampler s;  // LINEAR_MIPMAP_LINEAR
        const float got = grey(t, s, 2.25f);
        if (std::fabs(got - 0.275f) < 1e-5f)
            return lab::mistake("trilinear-weights-swapped", "the fraction weights the finer level, not the coarser",
                                "lambda 2.25 gives 0.275 = 0.25 x level 2 + 0.75 x level 3, expected 0.75 x level 2 + 0.25 x level 3 = 0.225");
        if (std::fabs(got - 0.225f) > 1e-5f) return format("lambda 2.25 reads %.4f; expected 0.225 (level k is k / 10)", got);
        if (std::fabs(grey(t, s, 3.0f) - 0.3f) > 1e-5f) return format("lambda 3 reads %.4f, expected level 3 alone: 0.3", grey(t, s, 3.0f));
        return "";
    });
    g.check(1, "a footprint larger than the texture reads the last level; no mipmaps reads level 0", []() -> std::string {
        const Texture t = level_coded();
        Sampler s;
        const float far = shaders::texture_grad({&t, s}, {0.3f, 0.6f}, {1e6f, 0}, {0, 1e6f}).x;
        if (std::fabs(far - 0.8f) > 1e-5f) return format("lambda ~ 28 on a chain of 9 levels reads %.4f, expected the 1x1 level, 0.8", far);
        s.mipmap = MipmapMode::None;
        if (grey(t, s, 3.0f) != 0.0f) return "minFilter LINEAR (no mipmaps) at lambda 3: expected level 0";
        return "";
    });
    g.check(2, "anisotropic filtering: probes along the long axis share it", []() -> std::string {
        const Texture t = random_texture(64);
        Sampler s;
        s.max_anisotropy = 16;
        const shaders::Footprint f = shaders::footprint(t, s, {8.0f / 64, 0}, {0, 1.0f / 64});
        if (f.probes == 8 && f.probe_step.x == 0.0f && f.probe_step.y != 0.0f)
            return lab::mistake("aniso-minor-axis", "the probes are spaced along the footprint's short axis",
                                "8 texels along x by 1 along y: the probes step along y, so the long direction still aliases");
        if (f.probes != 8 || std::fabs(f.lod) > 1e-4f || std::fabs(f.probe_step.x - 1.0f / 64) > 1e-7f || f.probe_step.y != 0.0f)
            return format("8 texels by 1, at most 16 probes: %d probes at lambda %.3f, step (%.4f, %.4f) texels; expected 8 probes at "
                          "lambda 0, one texel apart along x", f.probes, f.lod, f.probe_step.x * 64, f.probe_step.y * 64);
        s.max_anisotropy = 4;
        const shaders::Footprint g4 = shaders::footprint(t, s, {8.0f / 64, 0}, {0, 1.0f / 64});
        if (g4.probes != 4 || std::fabs(g4.lod - 1.0f) > 1e-4f)
            return format("8 texels by 1, at most 4 probes: %d probes at lambda %.3f; expected 4, each spanning 2 texels (lambda 1)",
                          g4.probes, g4.lod);
        return "";
    });
    g.check(2, "a long, narrow footprint is minified even where its probes read level 0", []() -> std::string {
        const Texture t = random_texture(64);
        Sampler s;
        s.max_anisotropy = 16;
        const glm::vec2 uv(0.41f, 0.37f), dx(2.5f / 64, 0), dy(0, 0.5f / 64);
        const shaders::Footprint f = shaders::footprint(t, s, dx, dy);
        if (std::fabs(f.base_lod - std::log2(2.5f)) > 1e-4f || f.probes != 5)
            return format("2.5 texels by 0.5: base_lod %.3f and %d probes, expected log2(2.5) and 5 (checks 3 and 8)", f.base_lod, f.probes);
        glm::vec4 want(0.0f);
        for (int i = 0; i < 5; ++i) want += shaders::sample_level(t, s, 0, uv + (static_cast<float>(i) - 2.0f) * f.probe_step, Filter::Linear);
        want /= 5.0f;
        const glm::vec4 got = shaders::texture_grad({&t, s}, uv, dx, dy);
        if (glm::length(got - shaders::sample_level(t, s, 0, uv, Filter::Linear)) < 1e-6f)
            return lab::mistake("aniso-magnified-by-probe-lod", "the probes' level decides magnification, not the whole footprint's",
                                "2.5 texels by 0.5: each of the 5 probes reads level 0 (lambda < 0), and the lookup returned one "
                                "magnified tap instead of their average: the footprint spans 2.5 texels, so it is minified");
        if (glm::length(got - want) > 1e-5f) return "2.5 texels by 0.5: not the average of the 5 probes at level 0";
        return "";
    });

    // The textured plane to the horizon: the reference's footprints (expected/), the student's lookups.
    const lab::FloatImage footprints = g.input("plane_footprints", plane_footprints);
    g.compare(3, "the plane to the horizon, trilinear", filtered_plane(footprints, Sampler{}), "plane_trilinear", 1e-4f, 0.001f);
    Sampler aniso;
    aniso.max_anisotropy = 8;
    g.compare(2, "the plane to the horizon, anisotropic 8x", filtered_plane(footprints, aniso), "plane_aniso8", 1e-4f, 0.001f);
    return g.finish();
}
