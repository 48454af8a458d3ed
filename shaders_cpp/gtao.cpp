#include "shaders_cpp/gtao.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::shaders {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 1.57079632679490f;

float saturate(float v) { return std::clamp(v, 0.0f, 1.0f); }

// The highest horizon seen walking from the pixel along `screen_dir` (pixels per unit of t):
// the largest cosine between the view vector and the direction to a depth-buffer point
// within the radius. Farther points fade toward the tangent-plane horizon `low_cos`, so
// occluders just outside the radius do not pop in (XeGTAO's distance falloff).
float horizon_cos(int x, int y, glm::vec2 screen_dir, float jitter, const GtaoInputs& in, const GtaoUniforms& u,
                  const glm::vec3& p, const glm::vec3& v, const glm::vec3& axis, float low_cos) {
    // Occluders fade out over the outer 10 % of the radius: enough to avoid popping, narrow
    // enough to keep to the hard radius the ray-traced reference uses (XeGTAO's default
    // fades over 61.5 %, which measured 0.064 vs 0.036 mean error on the corner test).
    const float falloff_range = 0.1f * u.radius;
    float best = low_cos;
    for (int step = 0; step < u.steps; ++step) {
        // Quadratic spacing puts more taps close to the pixel, where occluders matter most.
        float t = (static_cast<float>(step) + jitter) / static_cast<float>(u.steps);
        t *= t;
        glm::vec2 offset = screen_dir * t;
        if (glm::length(offset) < 1.0f) offset = glm::normalize(screen_dir);  // at least the next pixel
        const int sx = static_cast<int>(std::floor(static_cast<float>(x) + 0.5f + offset.x));
        const int sy = static_cast<int>(std::floor(static_cast<float>(y) + 0.5f + offset.y));
        if (sx < 0 || sy < 0 || sx >= in.position.width() || sy >= in.position.height()) break;
        const glm::vec4 s = in.position.at(sx, sy);
        if (s.w == 0.0f) continue;  // background occludes nothing
        // The tap lands on a pixel centre, a little off the slice plane: measure its angle in
        // the plane (drop its component along the slice axis), so a flat surface reads as
        // its own tangent and not as a hair of occlusion.
        glm::vec3 delta = glm::vec3(s) - p;
        const float dist = glm::length(delta);
        delta -= axis * glm::dot(delta, axis);
        const float in_plane = glm::length(delta);
        if (!(dist > 0.0f) || !(in_plane > 0.0f)) continue;
        const float weight = saturate((u.radius - dist) / falloff_range);  // 1 near, 0 at the radius
        const float shc = glm::dot(delta / in_plane, v);
        best = std::max(best, low_cos + (shc - low_cos) * weight);
    }
    return best;
}

}  // namespace

void gtao_budget(int samples, int& slices, int& steps) {
    slices = std::max(1, samples / 8);
    steps = std::max(1, samples / (2 * slices));
}

float gtao_fragment(int x, int y, const GtaoInputs& in, const GtaoUniforms& u) {
    const glm::vec4 frag = in.position.at(x, y);
    if (frag.w == 0.0f) return 1.0f;
    const glm::vec3 p(frag);
    const glm::vec3 n = in.normal.at(x, y);
    const bool ortho = u.projection[2][3] == 0.0f;
    const glm::vec3 v = ortho ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::normalize(-p);  // toward the eye
    // The radius in pixels at this depth (the projection's y scale maps view units to NDC).
    const float ndc_per_unit = u.projection[1][1] / (ortho ? 1.0f : std::fmax(-p.z, 1e-30f));
    const float radius_px = u.radius * ndc_per_unit * 0.5f * static_cast<float>(in.position.height());
    if (!(radius_px >= 1.0f)) return 1.0f;  // the radius covers less than a pixel: nothing to find

    const glm::vec3 noise = (*u.noise)[static_cast<std::size_t>((y / u.pixel_step % kNoiseSize) * kNoiseSize +
                                                                x / u.pixel_step % kNoiseSize)];
    const float slice_jitter = std::atan2(noise.y, noise.x) / (2.0f * kPi) + 0.5f;
    const float step_jitter = std::fabs(noise.x);
    float visibility = 0.0f;
    for (int slice = 0; slice < u.slices; ++slice) {
        const float phi = (static_cast<float>(slice) + slice_jitter) * kPi / static_cast<float>(u.slices);
        // The slice plane holds the view vector and this direction (view space, z = 0).
        const glm::vec3 direction(std::cos(phi), std::sin(phi), 0.0f);
        const glm::vec3 ortho_direction = direction - glm::dot(direction, v) * v;
        const glm::vec3 axis = glm::normalize(glm::cross(ortho_direction, v));
        // The normal projected into the slice plane, and its angle n from the view vector.
        const glm::vec3 projected_normal = n - axis * glm::dot(n, axis);
        const float projected_len = glm::length(projected_normal);
        if (!(projected_len > 1e-6f)) continue;  // the normal is the slice's axis: the arc is empty
        const float sign_n = glm::dot(ortho_direction, projected_normal) >= 0.0f ? 1.0f : -1.0f;
        const float cos_n = saturate(glm::dot(projected_normal, v) / projected_len);
        const float angle_n = sign_n * std::acos(cos_n);
        // Screen y points down, view y up.
        const glm::vec2 screen_dir = glm::vec2(direction.x, -direction.y) * radius_px;
        const float h1_cos = horizon_cos(x, y, screen_dir, step_jitter, in, u, p, v, axis, std::cos(angle_n + kHalfPi));
        const float h0_cos = horizon_cos(x, y, -screen_dir, step_jitter, in, u, p, v, axis, std::cos(angle_n - kHalfPi));
        // Horizon angles, clamped to the hemisphere around the projected normal.
        const float h0 = angle_n + std::max(-std::acos(std::clamp(h0_cos, -1.0f, 1.0f)) - angle_n, -kHalfPi);
        const float h1 = angle_n + std::min(std::acos(std::clamp(h1_cos, -1.0f, 1.0f)) - angle_n, kHalfPi);
        // The cosine-weighted visible arc between them, in closed form (the paper's eq. 10).
        const float sin_n = std::sin(angle_n);
        const float arc0 = (cos_n + 2.0f * h0 * sin_n - std::cos(2.0f * h0 - angle_n)) / 4.0f;
        const float arc1 = (cos_n + 2.0f * h1 * sin_n - std::cos(2.0f * h1 - angle_n)) / 4.0f;
        visibility += projected_len * (arc0 + arc1);
    }
    return saturate(visibility / static_cast<float>(u.slices));
}

}  // namespace tessera::shaders
