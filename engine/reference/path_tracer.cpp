#include "reference/path_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "pipeline/view_lights.hpp"
#include "reference/ao_estimator.hpp"
#include "reference/camera_ray.hpp"
#include "reference/sampling.hpp"
#include "reference/surface.hpp"
#include "shaders_cpp/lighting.hpp"
#include "shaders_cpp/texture.hpp"

namespace tessera::reference {
namespace {

struct Emitter {
    std::uint32_t instance, triangle;
    float area;
    glm::vec3 radiance;  // emissive factor (its texture is sampled at the point)
};

// Emitting triangles, picked in proportion to area x luminance (pbrt-v4's power light sampler).
struct EmitterSampler {
    std::vector<Emitter> emitters;
    std::vector<float> cdf;
    float total = 0.0f;

    EmitterSampler(const RayScene& rays) {
        const Scene& scene = rays.scene();
        for (std::uint32_t i = 0; i < rays.meshes().size(); ++i) {
            const WorldMesh& m = rays.meshes()[i];
            if (m.material < 0) continue;  // the default material does not emit
            const glm::vec3 le = scene.materials[static_cast<std::size_t>(m.material)].emissive;
            if (!(le.x + le.y + le.z > 0.0f)) continue;
            for (std::uint32_t t = 0; t < m.indices.size() / 3; ++t) {
                const glm::vec3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]],
                                &c = m.positions[m.indices[3 * t + 2]];
                const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
                const float power = area * (0.2126f * le.x + 0.7152f * le.y + 0.0722f * le.z);
                if (!(power > 0.0f) || !std::isfinite(power)) continue;
                emitters.push_back({i, t, area, le});
                total += power;
                cdf.push_back(total);
            }
        }
    }
    bool empty() const { return emitters.empty(); }
    // Returns the emitter and the probability of having picked it.
    const Emitter& pick(float u, float& probability) const {
        const auto it = std::upper_bound(cdf.begin(), cdf.end(), u * total);
        const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - cdf.begin()), cdf.size() - 1);
        probability = (cdf[i] - (i == 0 ? 0.0f : cdf[i - 1])) / total;
        return emitters[i];
    }
};

// The deferred pass's lights (pipeline/view_lights.hpp), in world space.
std::vector<shaders::ViewLight> punctual_lights(const Scene& scene, const FrameCamera& camera) {
    std::vector<shaders::ViewLight> out;
    for (const Light& l : scene.lights) out.push_back(to_view_light(l, glm::dmat4(1.0)));
    if (out.empty()) {  // the headlight is fixed in view space: turn it into world space
        shaders::ViewLight head = headlight();
        const glm::dmat3 to_world(glm::inverse(camera.view_d));
        head.direction = glm::normalize(glm::vec3(to_world * glm::dvec3(head.direction)));
        out.push_back(head);
    }
    return out;
}

// Irradiance at normal incidence from light `l` at point p, and the unit direction to it.
glm::vec3 light_irradiance(const shaders::ViewLight& l, const glm::vec3& p, glm::vec3& to_light, float& dist) {
    if (l.type == shaders::ViewLight::Type::Directional) {
        to_light = -l.direction;
        dist = std::numeric_limits<float>::infinity();
        return l.intensity;
    }
    const glm::vec3 d = l.position - p;
    dist = glm::length(d);
    const float dd = std::max(dist, 1e-3f);
    to_light = dist > 0.0f ? d / dist : glm::vec3(0.0f, 1.0f, 0.0f);
    float falloff = 1.0f / (dd * dd);
    if (l.range > 0.0f) {
        const float r = dd / l.range, w = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
        falloff *= w * w;
    }
    if (l.type == shaders::ViewLight::Type::Spot) {
        const float cd = glm::dot(l.direction, -to_light);
        const float t = std::clamp((cd - l.cos_outer) / std::max(l.cos_inner - l.cos_outer, 1e-4f), 0.0f, 1.0f);
        falloff *= t * t;
    }
    return l.intensity * falloff;
}

float offset_for(const glm::vec3& p) {
    return 1e-5f + 5e-7f * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
}

class Tracer {
public:
    Tracer(const RayScene& rays, const FrameCamera& camera, const PathTraceSettings& s)
        : rays_(rays), scene_(rays.scene()), s_(s), emitters_(rays), lights_(punctual_lights(rays.scene(), camera)) {
        area_ = s.lights == PathLights::Area || (s.lights == PathLights::Auto && !emitters_.empty());
    }

    // One path from `origin` along `dir`; `tnear` skips what lies before the near plane.
    glm::vec3 radiance(glm::vec3 origin, glm::vec3 dir, float tnear, Pcg32& rng) const {
        glm::vec3 result(0.0f), throughput(1.0f);
        for (int depth = 0; depth < s_.max_depth; ++depth) {
            const RayHit hit = rays_.intersect(origin, dir, depth == 0 ? tnear : 0.0f, std::numeric_limits<float>::infinity());
            if (!hit.hit) {
                if (depth > 0) result += throughput * s_.environment;
                break;
            }
            const Surface surf = surface_at(scene_, hit);
            const bool front = glm::dot(hit.geometric_normal, dir) < 0.0f;
            // Emission is counted where the camera sees it; at later bounces next-event
            // estimation has already counted it (and Punctual mode lights nothing with it).
            if (depth == 0 && (front || surf.double_sided)) result += throughput * surf.emission;
            const glm::vec3 ng = front ? hit.geometric_normal : -hit.geometric_normal;
            glm::vec3 ns = glm::dot(hit.shading_normal, ng) < 0.0f ? -hit.shading_normal : hit.shading_normal;
            const glm::vec3 p = hit.position + ng * offset_for(hit.position);
            result += throughput * surf.albedo / kPi * direct_light(p, ns, ng, rng);
            // Bounce: cosine-weighted, so throughput x (albedo/pi) x cos / pdf = albedo.
            const glm::vec3 next = Frame(ns).to_world(cosine_hemisphere(rng.next_float(), rng.next_float()));
            if (glm::dot(next, ng) <= 0.0f) break;
            throughput *= surf.albedo;
            if (depth >= 3) {
                const float q = std::min(0.95f, std::max({throughput.x, throughput.y, throughput.z}));
                if (rng.next_float() >= q) break;
                throughput /= q;
            }
            origin = p;
            dir = next;
        }
        return result;
    }

private:
    // Incident irradiance-weighted radiance: sum over lights of E cos, one emitter sample.
    glm::vec3 direct_light(const glm::vec3& p, const glm::vec3& n, const glm::vec3& ng, Pcg32& rng) const {
        glm::vec3 sum(0.0f);
        if (!area_) {
            for (const shaders::ViewLight& l : lights_) {
                glm::vec3 wi;
                float dist;
                const glm::vec3 e = light_irradiance(l, p, wi, dist);
                const float cos_theta = glm::dot(n, wi);
                if (!(cos_theta > 0.0f) || glm::dot(ng, wi) <= 0.0f) continue;
                if (!rays_.occluded(p, wi, 0.0f, std::isfinite(dist) ? dist * (1.0f - 1e-4f) : dist)) sum += e * cos_theta;
            }
            return sum;
        }
        if (emitters_.empty()) return sum;
        float pick_probability;
        const Emitter& em = emitters_.pick(rng.next_float(), pick_probability);
        const WorldMesh& m = rays_.meshes()[em.instance];
        const std::uint32_t* tri = &m.indices[3 * static_cast<std::size_t>(em.triangle)];
        // A uniform point on the triangle (pbrt-v4's SampleUniformTriangle, sqrt form).
        const float su = std::sqrt(rng.next_float()), v = rng.next_float();
        const float b0 = 1.0f - su, b1 = su * (1.0f - v), b2 = su * v;
        const glm::vec3 y = m.positions[tri[0]] * b0 + m.positions[tri[1]] * b1 + m.positions[tri[2]] * b2;
        glm::vec3 ny = glm::normalize(glm::cross(m.positions[tri[1]] - m.positions[tri[0]], m.positions[tri[2]] - m.positions[tri[0]]));
        const glm::vec3 d = y - p;
        const float dist2 = glm::dot(d, d), dist = std::sqrt(dist2);
        if (!(dist > 0.0f)) return sum;
        const glm::vec3 wi = d / dist;
        const Material& mat = scene_.materials[static_cast<std::size_t>(m.material)];
        float cos_y = -glm::dot(ny, wi);
        if (mat.double_sided) cos_y = std::fabs(cos_y);
        const float cos_x = glm::dot(n, wi);
        if (!(cos_y > 0.0f) || !(cos_x > 0.0f) || glm::dot(ng, wi) <= 0.0f) return sum;
        if (rays_.occluded(p, wi, 0.0f, dist * (1.0f - 1e-4f))) return sum;
        glm::vec3 le = em.radiance;
        if (mat.emissive_texture >= 0 && static_cast<std::size_t>(mat.emissive_texture) < scene_.textures.size() && !m.uv0.empty()) {
            const glm::vec2 uv = m.uv0[tri[0]] * b0 + m.uv0[tri[1]] * b1 + m.uv0[tri[2]] * b2;
            le *= glm::vec3(shaders::texture(scene_.textures[static_cast<std::size_t>(mat.emissive_texture)], uv));
        }
        // Area measure to solid angle: dw = cos_y dA / r^2; pdf_A = 1 / area.
        return le * (cos_x * cos_y / dist2) * (em.area / pick_probability);
    }

    const RayScene& rays_;
    const Scene& scene_;
    const PathTraceSettings& s_;
    EmitterSampler emitters_;
    std::vector<shaders::ViewLight> lights_;
    bool area_ = false;
};

}  // namespace

ImageRGB32F path_trace(const RayScene& rays, const FrameCamera& camera, int width, int height,
                       const PathTraceSettings& s, ThreadPool& pool) {
    ImageRGB32F out(width, height, glm::vec3(0.0f));
    const Tracer tracer(rays, camera, s);
    const CameraRays rays_of(camera, width, height);
    for_each_pixel(pool, width, height, [&](int x, int y) {
        // Every path through the pixel centre, as the rasterizer samples.
        const CameraRay ray = rays_of.at(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        Pcg32 rng = pixel_rng(s.seed, x, y, width);
        glm::vec3 sum(0.0f);
        for (int i = 0; i < s.spp; ++i) sum += tracer.radiance(ray.origin, ray.direction, ray.tnear, rng);
        out.at(x, y) = sum / static_cast<float>(s.spp);
    });
    return out;
}

}  // namespace tessera::reference
