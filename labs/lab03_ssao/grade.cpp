// Lab 3 grader: the SSAO shader (TBN, sample loop, projection, depth compare, range check).
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "../common/lab_inputs.hpp"
#include "core/rng.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"
#include "simd/dispatch.hpp"

using namespace tessera;
using lab::format;

namespace {

std::vector<glm::vec3> to_vectors(const lab::FloatImage& f) {
    std::vector<glm::vec3> v;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) v.emplace_back(f.at(x, y, 0), f.at(x, y, 1), f.at(x, y, 2));
    return v;
}

lab::FloatImage vectors_image(const std::vector<glm::vec3>& v) {
    ImageRGB32F img(static_cast<int>(v.size()), 1);
    for (std::size_t i = 0; i < v.size(); ++i) img.data()[i] = v[i];
    return lab::to_float_image(img);
}

std::string orthonormal(const glm::mat3& m, const glm::vec3& n) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(m[i].x) || !std::isfinite(m[i].y) || !std::isfinite(m[i].z)) return format("column %d is not finite", i);
        if (std::fabs(glm::length(m[i]) - 1.0f) > 1e-3f) return format("column %d has length %.4f, not 1", i, glm::length(m[i]));
        for (int j = i + 1; j < 3; ++j)
            if (std::fabs(glm::dot(m[i], m[j])) > 1e-3f) return format("columns %d and %d are not perpendicular (dot %.4f)", i, j, glm::dot(m[i], m[j]));
    }
    return glm::length(m[2] - n) < 1e-4f ? "" : "the third column is not the normal";
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab03_ssao", "the SSAO shader", argc, argv);
    Pcg32 rng(3);
    auto random_unit = [&] {
        glm::vec3 v(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f);
        return glm::length(v) > 1e-3f ? glm::normalize(v) : glm::vec3(0, 0, 1);
    };

    g.check(2, "the TBN is orthonormal, with the normal as its third column", [&]() -> std::string {
        for (int i = 0; i < 500; ++i) {
            const glm::vec3 n = random_unit(), noise(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, 0.0f);
            const std::string e = orthonormal(shaders::ssao_tbn(n, noise), n);
            if (!e.empty()) return format("normal (%.2f, %.2f, %.2f), noise (%.2f, %.2f, 0): ", n.x, n.y, n.z, noise.x, noise.y) + e;
        }
        return "";
    });
    g.check(2, "the tangent is the noise vector made perpendicular to the normal (Gram-Schmidt)", [&]() -> std::string {
        for (int i = 0; i < 200; ++i) {
            const glm::vec3 n = random_unit(), noise(rng.next_float() * 2 - 1, rng.next_float() * 2 - 1, 0.0f);
            const glm::vec3 t = shaders::ssao_tbn(n, noise)[0];
            const glm::vec3 want = noise - n * glm::dot(noise, n);
            if (glm::length(want) < 1e-2f) continue;
            if (glm::dot(t, glm::normalize(want)) < 0.999f) return "the tangent is not normalize(noise - n (noise . n))";
        }
        return "";
    });
    g.check(2, "a noise vector parallel to the normal still gives a basis (no NaN)", [&]() -> std::string {
        for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)}) {
            const std::string e = orthonormal(shaders::ssao_tbn(n, n * 0.7f), n);
            if (!e.empty()) return format("noise parallel to normal (%g, %g, %g): ", n.x, n.y, n.z) + e;
        }
        return "";
    });

    const auto kernel = to_vectors(g.input("kernel16", [] { return vectors_image(shaders::make_ssao_kernel(16, shaders::KernelShape::Biased, 1)); }));
    const auto noise_v = to_vectors(g.input("noise", [] {
        const auto n = shaders::make_ssao_noise(16, 1);
        return vectors_image(std::vector<glm::vec3>(n.begin(), n.end()));
    }));
    shaders::NoiseTexture noise{};
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = noise_v[i];
    shaders::SsaoUniforms u;
    u.kernel = &kernel;
    u.noise = &noise;
    u.radius = 0.1f;
    u.bias = 0.0025f;

    g.check(2, "an open plane facing the camera is unoccluded (AO = 1)", [&]() -> std::string {
        ImageRGBA32F pos(64, 48);
        ImageRGB32F nrm(64, 48, glm::vec3(0, 0, 1));
        const glm::mat4 proj = glm::perspective(0.8f, 64.0f / 48.0f, 0.1f, 100.0f);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const float nx = (x + 0.5f) / 32.0f - 1.0f, ny = 1.0f - (y + 0.5f) / 24.0f;
                pos.at(x, y) = glm::vec4(nx * 2.0f / proj[0][0], ny * 2.0f / proj[1][1], -2.0f, 1.0f);
            }
        shaders::SsaoUniforms uu = u;
        uu.projection = proj;
        const ImageR32F depth = shaders::view_depth_of(pos);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const float ao = shaders::ssao_at(x, y, {pos, nrm, depth}, uu);
                if (std::fabs(ao - 1.0f) > 1e-4f) return format("AO is %.3f at pixel (%d, %d) of an open plane; nothing occludes it", ao, x, y);
            }
        return "";
    });

    const ImageRGBA32F position = lab::to_rgba32f(g.input("position", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.position); }));
    const ImageRGB32F normal = lab::to_rgb32f(g.input("normal", [&] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.normal); }));
    u.projection = resolve_camera(make_cornell_box(), lab::cornell_settings()).projection;
    const ImageR32F depth = shaders::view_depth_of(position);
    const shaders::SsaoInputs in{position, normal, depth};
    ImageR32F ao(position.width(), position.height(), 1.0f);
    for (int y = 0; y < ao.height(); ++y)
        for (int x = 0; x < ao.width(); ++x) ao.at(x, y) = shaders::ssao_at(x, y, in, u);
    // What `tessera render` runs: the same file on the CPU's widest lanes.
    const std::optional<simd::Isa> widest = simd::available_isas().front();
    ImageR32F ao_lanes(position.width(), position.height(), -1.0f);
    simd::with_lane_type(widest, [&]<class Float>() {
        shaders::ssao_block<Float>({0, ao.width(), 0, ao.height(), 1}, in, u, ao_lanes, nullptr);
    });

    g.check(1, "background pixels get AO = 1, and no pixel is NaN", [&]() -> std::string {
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x) {
                if (!std::isfinite(ao.at(x, y))) return format("AO at pixel (%d, %d) is not finite", x, y);
                if (position.at(x, y).w == 0.0f && ao.at(x, y) != 1.0f) return format("background pixel (%d, %d) has AO %.3f", x, y, ao.at(x, y));
                if (ao.at(x, y) < 0.0f || ao.at(x, y) > 1.0f) return format("AO at pixel (%d, %d) is %.3f, outside [0, 1]", x, y, ao.at(x, y));
            }
        return "";
    });
    g.check(2, "the Cornell box's creases are occluded", [&]() -> std::string {
        int dark = 0, covered = 0;
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x)
                if (position.at(x, y).w != 0.0f) ++covered, dark += ao.at(x, y) < 0.8f;
        return dark > covered / 100 ? "" : format("only %d of %d covered pixels have AO < 0.8: the corners and the blocks' bases should be dark", dark, covered);
    });
    g.check(1, "the lanes (" + simd::isa_name(*widest) + ", what tessera render runs) give what one pixel at a time gives", [&]() -> std::string {
        for (int y = 0; y < ao.height(); ++y)
            for (int x = 0; x < ao.width(); ++x)
                if (std::memcmp(&ao.at(x, y), &ao_lanes.at(x, y), sizeof(float)) != 0)
                    return format("pixel (%d, %d): %.6f one pixel at a time, %.6f on lanes; use select() and masks, never a branch on one lane's value, "
                                  "and no state kept between calls", x, y, ao.at(x, y), ao_lanes.at(x, y));
        return "";
    });
    g.compare(6, "Cornell box: AO equals the reference", lab::to_float_image(ao), "ao", 0.01f, 0.005f);
    return g.finish();
}
