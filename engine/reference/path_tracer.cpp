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
#include "shaders_cpp/brdf.hpp"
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

// How a path continues from a surface: the lobe it bounces into and the BRDF it is lit with.
// Scenes of rough dielectrics only are Lambertian (what the deferred pass's Blinn-Phong frame
// also is, but for its small specular term); the others use glTF's BRDF, the function the
// lighting shader calls (shaders_cpp/brdf.cpp).
struct Shading {
    shaders::BrdfMaterial<float> material;
    glm::vec3 n, ng, v;  // shading normal (on ng's side), geometric normal, to the eye
    bool gltf = false;

    glm::vec3 f(const glm::vec3& l) const {
        if (!gltf) return glm::vec3(material.base_color) / kPi;
        const shaders::BrdfTerms<float> t = shaders::brdf_metallic_roughness<float>(material, n, l, v);
        return glm::vec3(t.diffuse) + glm::vec3(t.specular);
    }
    // The probability of sampling the specular lobe: its share of the reflectance at this
    // angle, kept in [0.1, 0.9] so that neither lobe goes unsampled.
    float specular_share() const {
        if (!gltf) return 0.0f;
        const shaders::BrdfTerms<float> a = shaders::ambient_reflectance<float>(material, std::max(glm::dot(n, v), 1e-4f));
        const float s = luminance(glm::vec3(a.specular)), d = luminance(glm::vec3(a.diffuse));
        return std::clamp(s / std::max(s + d, 1e-6f), 0.1f, 0.9f);
    }
    float alpha() const { return std::max(material.roughness * material.roughness, shaders::kMinBrdfAlpha); }
    // The GGX lobe's density of l: D(h) (n.h) / (4 v.h) (Walter et al. 2007, eq. 14 and 38).
    float specular_pdf(const glm::vec3& l) const {
        const glm::vec3 h = glm::normalize(v + l);
        const float n_dot_h = std::max(glm::dot(n, h), 0.0f), v_dot_h = std::max(glm::dot(v, h), 1e-6f);
        return shaders::distribution_ggx<float>(n_dot_h, alpha()) * n_dot_h / (4.0f * v_dot_h);
    }
    static float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

    // A direction from the mixture of the two lobes, its weight f cos / pdf; false if it leaves
    // below the surface.
    bool sample(Pcg32& rng, glm::vec3& l, glm::vec3& weight) const {
        const float share = specular_share();
        const float u0 = share > 0.0f ? rng.next_float() : 1.0f;  // a Lambertian path draws what it always drew
        const float u1 = rng.next_float(), u2 = rng.next_float();
        const Frame frame(n);
        if (u0 < share) {  // h from D(h) (n.h): tan^2 theta = alpha^2 u / (1 - u)
            const float a2 = alpha() * alpha();
            const float cos_h = std::sqrt((1.0f - u1) / (1.0f + (a2 - 1.0f) * u1)), sin_h = std::sqrt(std::max(0.0f, 1.0f - cos_h * cos_h));
            const glm::vec3 h = frame.to_world({sin_h * std::cos(2.0f * kPi * u2), sin_h * std::sin(2.0f * kPi * u2), cos_h});
            l = 2.0f * glm::dot(v, h) * h - v;
        } else {
            l = frame.to_world(cosine_hemisphere(u1, u2));
        }
        const float cos_l = glm::dot(n, l);
        if (!(cos_l > 0.0f) || glm::dot(l, ng) <= 0.0f) return false;
        const float pdf = share * (share > 0.0f ? specular_pdf(l) : 0.0f) + (1.0f - share) * cos_l / kPi;
        if (!(pdf > 0.0f)) return false;
        weight = f(l) * (cos_l / pdf);
        return std::isfinite(weight.x) && std::isfinite(weight.y) && std::isfinite(weight.z);
    }
};

class Tracer {
public:
    Tracer(const RayScene& rays, const FrameCamera& camera, const PathTraceSettings& s)
        : rays_(rays), scene_(rays.scene()), s_(s), emitters_(rays), lights_(punctual_lights(rays.scene(), camera)) {
        area_ = s.lights == PathLights::Area || (s.lights == PathLights::Auto && !emitters_.empty());
        gltf_ = scene_.uses_metallic_roughness();
        alpha_ = scene_.uses_alpha(AlphaMode::Mask) || scene_.uses_alpha(AlphaMode::Blend);
    }

    // One path from `origin` along `dir`; `tnear` skips what lies before the near plane.
    glm::vec3 radiance(glm::vec3 origin, glm::vec3 dir, float tnear, Pcg32& rng) const {
        glm::vec3 result(0.0f), throughput(1.0f);
        for (int depth = 0; depth < s_.max_depth; ++depth) {
            Surface surf;
            const RayHit hit = first_stop(origin, dir, depth == 0 ? tnear : 0.0f, std::numeric_limits<float>::infinity(), rng, &surf);
            if (!hit.hit) {
                if (depth > 0) result += throughput * sky(dir);
                break;
            }
            const bool front = glm::dot(hit.geometric_normal, dir) < 0.0f;
            // Emission is counted where the camera sees it; at later bounces next-event
            // estimation has already counted it (and Punctual mode lights nothing with it).
            if (depth == 0 && (front || surf.double_sided)) result += throughput * surf.emission;
            const glm::vec3 ng = front ? hit.geometric_normal : -hit.geometric_normal;
            const glm::vec3 ns = glm::dot(surf.normal, ng) < 0.0f ? -surf.normal : surf.normal;
            const glm::vec3 p = hit.position + ng * offset_for(hit.position);
            const Shading sh{{shaders::vec3<float>(surf.albedo), surf.metallic, surf.roughness}, ns, ng, -dir, gltf_};
            result += throughput * direct_light(p, sh, rng);
            glm::vec3 next, weight;
            if (!sh.sample(rng, next, weight)) break;
            throughput *= weight;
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
    // The sky an escaping ray sees: uniform for the lecture's scenes; for glTF's BRDF the
    // deferred pass's sky (shaders_cpp/lighting.cpp), 1.5 x above the horizon (world +Y) and
    // 0.5 x below, whose irradiance is exactly the deferred diffuse term k_a (1 + n.up / 2).
    float sky(const glm::vec3& dir) const { return s_.environment * (gltf_ ? (dir.y > 0.0f ? 1.5f : 0.5f) : 1.0f); }

    // The closest hit where the ray stops: past cut-out (MASK) texels, and through blended
    // surfaces with probability 1 - alpha. Without alpha materials, the closest hit.
    RayHit first_stop(glm::vec3 origin, const glm::vec3& dir, float tnear, float tfar, Pcg32& rng, Surface* surf) const {
        for (int layer = 0; layer < 256; ++layer) {
            const RayHit hit = rays_.intersect(origin, dir, tnear, tfar);
            if (!hit.hit) return hit;
            const Surface s = surface_at(scene_, hit);
            if (!alpha_ || s.stops(rng.next_float())) {
                if (surf) *surf = s;
                return hit;
            }
            // Go on from just past the hit (offset along the ray, so a grazing ray does not stall).
            const float step = offset_for(hit.position);
            origin = hit.position + dir * step;
            tnear = 0.0f;
            tfar = std::isfinite(tfar) ? tfar - hit.t - step : tfar;
            if (!(tfar > 0.0f)) return {};
        }
        return {};
    }
    bool occluded(const glm::vec3& p, const glm::vec3& dir, float tfar, Pcg32& rng) const {
        if (!alpha_) return rays_.occluded(p, dir, 0.0f, tfar);
        return first_stop(p, dir, 0.0f, tfar, rng, nullptr).hit;
    }

    // Reflected radiance from the lights toward sh.v: sum over lights of f E cos, or one
    // emitter sample.
    glm::vec3 direct_light(const glm::vec3& p, const Shading& sh, Pcg32& rng) const {
        glm::vec3 sum(0.0f);
        if (!area_) {
            for (const shaders::ViewLight& l : lights_) {
                glm::vec3 wi;
                float dist;
                const glm::vec3 e = light_irradiance(l, p, wi, dist);
                const float cos_theta = glm::dot(sh.n, wi);
                if (!(cos_theta > 0.0f) || glm::dot(sh.ng, wi) <= 0.0f) continue;
                if (!occluded(p, wi, std::isfinite(dist) ? dist * (1.0f - 1e-4f) : dist, rng)) sum += sh.f(wi) * e * cos_theta;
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
        const float cos_x = glm::dot(sh.n, wi);
        if (!(cos_y > 0.0f) || !(cos_x > 0.0f) || glm::dot(sh.ng, wi) <= 0.0f) return sum;
        if (occluded(p, wi, dist * (1.0f - 1e-4f), rng)) return sum;
        glm::vec3 le = em.radiance;
        if (mat.emissive_texture >= 0 && static_cast<std::size_t>(mat.emissive_texture) < scene_.textures.size() && !m.uv0.empty()) {
            const glm::vec2 uv = m.uv0[tri[0]] * b0 + m.uv0[tri[1]] * b1 + m.uv0[tri[2]] * b2;
            le *= glm::vec3(shaders::texture(scene_.textures[static_cast<std::size_t>(mat.emissive_texture)], uv));
        }
        // Area measure to solid angle: dw = cos_y dA / r^2; pdf_A = 1 / area.
        return sh.f(wi) * le * (cos_x * cos_y / dist2) * (em.area / pick_probability);
    }

    const RayScene& rays_;
    const Scene& scene_;
    const PathTraceSettings& s_;
    EmitterSampler emitters_;
    std::vector<shaders::ViewLight> lights_;
    bool area_ = false;
    bool gltf_ = false;   // glTF's BRDF, not Lambert
    bool alpha_ = false;  // some material cuts out or blends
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
