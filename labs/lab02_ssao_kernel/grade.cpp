// Lab 2 grader: the SSAO kernel and the noise texture.
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "../common/grader.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

using namespace tessera;
using lab::format;
using shaders::KernelShape;

namespace {

lab::FloatImage as_image(const std::vector<glm::vec3>& v, int width) {
    ImageRGB32F img(width, static_cast<int>(v.size()) / width);
    for (std::size_t i = 0; i < v.size(); ++i) img.data()[i] = v[i];
    return lab::to_float_image(img);
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab02_ssao_kernel", "the SSAO kernel and noise texture (CPU side)", argc, argv);

    g.check(1, "the kernel has the requested number of samples", []() -> std::string {
        for (int n : {1, 16, 64}) {
            const auto k = shaders::make_ssao_kernel(n, KernelShape::Biased, 1);
            if (static_cast<int>(k.size()) != n) return format("asked for %d samples, got %zu", n, k.size());
        }
        return "";
    });
    g.check(2, "every sample is in the +Z hemisphere", []() -> std::string {
        for (auto shape : {KernelShape::Biased, KernelShape::Unbiased}) {
            const auto k = shaders::make_ssao_kernel(64, shape, 1);
            int below = 0;
            for (const auto& v : k) below += v.z < 0.0f;
            for (std::size_t i = 0; i < k.size(); ++i) {
                if (k[i].z >= 0.0f) continue;
                const std::string evidence = format("kernel sample %zu has z = %.3f < 0: it is outside the hemisphere", i, k[i].z);
                if (below > 16)
                    return lab::mistake("z-full-range", "z is drawn in [-1, 1], as for the full sphere",
                                        evidence + format("; %d of 64 are below the surface: the hemisphere's z is in [0, 1]", below));
                return evidence;
            }
        }
        return "";
    });
    g.check(2, "every sample is inside the unit sphere, and they are not all zero", []() -> std::string {
        const auto k = shaders::make_ssao_kernel(64, KernelShape::Unbiased, 1);
        float longest = 0.0f;
        for (std::size_t i = 0; i < k.size(); ++i) {
            const float len = glm::length(k[i]);
            if (len > 1.0f + 1e-5f)
                return lab::mistake("not-normalised", "the random vector is not normalised before its random length",
                                    format("kernel sample %zu has length %.3f > 1: a point of the box [-1, 1]^2 x [0, 1] is up to "
                                           "sqrt(3) long; normalising puts it on the hemisphere first", i, len));
            if (!std::isfinite(len)) return format("kernel sample %zu is not finite", i);
            longest = std::fmax(longest, len);
        }
        return longest > 0.5f ? "" : "every sample is (nearly) zero: did you draw the random vector and its length?";
    });
    g.check(2, "samples are scaled by a random length in [0, 1)", []() -> std::string {
        const auto k = shaders::make_ssao_kernel(256, KernelShape::Unbiased, 3);
        double mean = 0.0;
        for (const auto& v : k) mean += glm::length(v);
        mean /= static_cast<double>(k.size());
        // Unit vectors times U(0, 1): mean length 1/2.
        if (std::fabs(mean - 0.5) < 0.06) return "";
        const std::string evidence = format("mean sample length %.3f; unit vectors scaled by random(0, 1) average 0.5", mean);
        if (std::fabs(mean - 1.0) < 1e-4)
            return lab::mistake("no-random-length", "every sample is on the hemisphere's surface: the random length is missing",
                                evidence + "; without it no sample lies close to P, where occluders matter most");
        return evidence;
    });
    g.check(2, "the centre bias scales sample i by lerp(0.1, 1, (i/N)^2)", []() -> std::string {
        const int n = 32;
        const auto b = shaders::make_ssao_kernel(n, KernelShape::Biased, 5), u = shaders::make_ssao_kernel(n, KernelShape::Unbiased, 5);
        // The scale of the first and the last sample: near 0.1 and 1, or the other way round.
        const float first = glm::length(b[0]) / glm::length(u[0]), last = glm::length(b[n - 1]) / glm::length(u[n - 1]);
        if (first > 0.9f && last < 0.2f)
            return lab::mistake("bias-reversed", "the centre bias runs the wrong way: the first samples are long, the last short",
                                format("sample 0 is scaled by %.3f and sample %d by %.3f: lerp(0.1, 1, (i/N)^2) starts at 0.1", first, n - 1, last));
        for (int i = 0; i < n; ++i) {
            const float t = static_cast<float>(i) / n, scale = 0.1f + 0.9f * t * t;
            if (glm::length(b[static_cast<std::size_t>(i)] - u[static_cast<std::size_t>(i)] * scale) > 1e-5f)
                return format("sample %d: biased %.4f long, expected uniform's %.4f x %.3f", i, glm::length(b[static_cast<std::size_t>(i)]),
                              glm::length(u[static_cast<std::size_t>(i)]), scale);
        }
        return "";
    });
    g.check(1, "the full-sphere kernel has samples below the surface", []() -> std::string {
        const auto k = shaders::make_ssao_kernel(128, KernelShape::Sphere, 1);
        int below = 0;
        for (const auto& v : k) below += v.z < 0.0f;
        return below > 32 && below < 96 ? "" : format("%d of 128 full-sphere samples have z < 0; about half should", below);
    });
    g.check(2, "the noise texture holds 16 different rotations about Z", []() -> std::string {
        const auto noise = shaders::make_ssao_noise(16, 1);
        std::set<std::pair<float, float>> distinct;
        for (std::size_t i = 0; i < noise.size(); ++i) {
            const glm::vec3 v = noise[i];
            if (v.z != 0.0f)
                return lab::mistake("noise-with-z", "the noise vectors are not in the tangent plane",
                                    format("noise texel %zu has z = %g: rotations about tangent-space Z have z = 0, or the TBN's "
                                           "tangent tilts with the noise", i, v.z));
            if (std::fabs(v.x) > 1.0f || std::fabs(v.y) > 1.0f) return format("noise texel %zu is outside [-1, 1]^2", i);
            distinct.insert({v.x, v.y});
        }
        return distinct.size() == 16 ? "" : format("only %zu different noise vectors among 16", distinct.size());
    });
    g.check(1, "the same seed gives the same kernel, another seed another", []() -> std::string {
        const auto a = shaders::make_ssao_kernel(16, KernelShape::Biased, 7), b = shaders::make_ssao_kernel(16, KernelShape::Biased, 7);
        const auto c = shaders::make_ssao_kernel(16, KernelShape::Biased, 8);
        if (a != b) return "two kernels from seed 7 differ";
        return a != c ? "" : "seeds 7 and 8 gave the same kernel";
    });
    // The exact numbers: the random draws must come in the handout's order. The same numbers
    // with x and y exchanged are the same draws in another order.
    g.diagnose("draw-order", "the random numbers are drawn in another order than the handout's (x, y, z, then the length)", [&]() -> std::string {
        const auto want = g.input("kernel64", [] { return as_image(shaders::make_ssao_kernel(64, KernelShape::Biased, 1), 8); });
        const auto got = shaders::make_ssao_kernel(64, KernelShape::Biased, 1);
        bool same = true, swapped = true;
        for (std::size_t i = 0; i < got.size(); ++i) {
            const int x = static_cast<int>(i % 8), y = static_cast<int>(i / 8);
            const glm::vec3 w(want.at(x, y, 0), want.at(x, y, 1), want.at(x, y, 2));
            same = same && glm::length(got[i] - w) < 1e-6f;
            swapped = swapped && glm::length(got[i] - glm::vec3(w.y, w.x, w.z)) < 1e-6f;
        }
        return !same && swapped ? "your kernel is the reference's with x and y exchanged: the first number is x, the second y" : "";
    });
    g.compare(3, "the kernel (64 samples, seed 1) equals the reference", as_image(shaders::make_ssao_kernel(64, KernelShape::Biased, 1), 8),
              "kernel64", 1e-6f);
    const auto noise = shaders::make_ssao_noise(64, 1);
    g.compare(2, "the noise texture (seed 1) equals the reference", as_image(std::vector<glm::vec3>(noise.begin(), noise.end()), 4),
              "noise", 1e-6f);
    return g.finish();
}
