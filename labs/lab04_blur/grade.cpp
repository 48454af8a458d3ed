// Lab 4 grader: the 4x4 box blur and the depth-aware (bilateral) blur.
#include <algorithm>
#include <cmath>

#include "../common/lab_inputs.hpp"
#include "shaders_cpp/blur.hpp"
#include "shaders_cpp/ssao.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

using namespace tessera;
using lab::format;

namespace {

template <class Fn>
ImageR32F apply(const ImageR32F& in, const Fn& fn) {
    ImageR32F out(in.width(), in.height());
    for (int y = 0; y < in.height(); ++y)
        for (int x = 0; x < in.width(); ++x) out.at(x, y) = fn(x, y);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    lab::Grader g("lab04_blur", "blurring the AO: box, then depth-aware", argc, argv);

    g.check(1, "the box blur keeps a constant image constant (edges included)", []() -> std::string {
        const ImageR32F c(20, 12, 0.6f);
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 20; ++x) {
                const float v = shaders::blur_box4(x, y, c);
                if (std::fabs(v - 0.6f) <= 1e-5f) continue;
                const std::string evidence = format("pixel (%d, %d): %.4f from a constant 0.6", x, y, v);
                if (std::fabs(v - 0.6f * 25.0f / 16.0f) < 1e-4f)
                    return lab::mistake("window-5x5", "25 taps divided by 16: offsets -2..2 make a 5x5 window, not the 4x4 tile", evidence);
                return evidence + " (clamp at the borders)";
            }
        return "";
    });
    g.check(2, "the box blur averages exactly the 16 taps at offsets -2..1", []() -> std::string {
        ImageR32F impulse(12, 12, 0.0f);
        impulse.at(6, 6) = 16.0f;
        // Where the impulse spreads is the window, mirrored: pixel x reads x + d for d in -2..1.
        int x0 = 12, x1 = -1, y0 = 12, y1 = -1;
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x)
                if (shaders::blur_box4(x, y, impulse) != 0.0f) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        if (x1 - x0 == 3 && y1 - y0 == 3 && (x0 != 5 || y0 != 5))
            return lab::mistake("window-shifted", "the 4x4 window is shifted by a pixel",
                                format("an impulse at (6, 6) spreads to x %d..%d, y %d..%d: the window reads offsets %d..%d, not -2..1, "
                                       "so the blurred AO moves by a pixel against the G-buffer", x0, x1, y0, y1, 6 - x1, 6 - x0));
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                const bool in_window = x - 6 >= -1 && x - 6 <= 2 && y - 6 >= -1 && y - 6 <= 2;  // 6 = x + d, d in -2..1
                const float v = shaders::blur_box4(x, y, impulse), want = in_window ? 1.0f : 0.0f;
                if (std::fabs(v - want) > 1e-5f)
                    return format("an impulse of 16 at (6, 6) gives %.3f at (%d, %d), expected %.0f", v, x, y, want);
            }
        return "";
    });
    g.check(2, "the box blur removes the 4x4 noise pattern completely", []() -> std::string {
        ImageR32F tiled(24, 24);
        const float pattern[16] = {0.2f, 0.9f, 0.5f, 0.7f, 0.1f, 0.3f, 0.8f, 0.6f, 0.4f, 1.0f, 0.0f, 0.5f, 0.3f, 0.7f, 0.9f, 0.2f};
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) tiled.at(x, y) = pattern[(y % 4) * 4 + x % 4];
        float lo = 1.0f, hi = 0.0f;
        for (int y = 2; y < 22; ++y)
            for (int x = 2; x < 22; ++x) {
                const float v = shaders::blur_box4(x, y, tiled);
                lo = std::fmin(lo, v), hi = std::fmax(hi, v);
            }
        return hi - lo < 1e-5f ? "" : format("a tiled 4x4 pattern still varies by %.3f after the blur: a 4x4 window should cancel it", hi - lo);
    });

    // Two planes, near (z = -1, AO 0) on the left and far (z = -5, AO 1) on the right.
    ImageRGBA32F step_pos(16, 8);
    ImageR32F step_ao(16, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            step_pos.at(x, y) = glm::vec4(0.0f, 0.0f, x < 8 ? -1.0f : -5.0f, 1.0f);
            step_ao.at(x, y) = x < 8 ? 0.0f : 1.0f;
        }
    // Whether the weights are normalised: then a constant AO stays constant, whatever they are.
    const ImageR32F constant(16, 8, 0.6f);
    bool normalised = true;
    for (int x = 0; x < 16; ++x) normalised = normalised && std::fabs(shaders::blur_bilateral4(x, 4, constant, step_pos, 0.05f) - 0.6f) < 1e-5f;
    g.check(2, "the depth-aware blur does not bleed across a depth step", [&]() -> std::string {
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 16; ++x) {
                const float v = shaders::blur_bilateral4(x, y, step_ao, step_pos, 0.05f);
                if (std::fabs(v - step_ao.at(x, y)) <= 0.01f) continue;
                const std::string evidence = format("pixel (%d, %d), next to a 4 m depth step: %.3f, expected %.0f", x, y, v, step_ao.at(x, y));
                // On the far side every same-depth tap reads 1: a mean below 1 there, by exactly
                // the share of taps across the step, is a sum divided by 16 instead of by the weights.
                int same = 0;
                for (int dx = -2; dx < 2; ++dx) same += (std::clamp(x + dx, 0, 15) >= 8) == (x >= 8);
                if (x >= 8 && std::fabs(v - static_cast<float>(same * 4) / 16.0f) < 0.01f)
                    return lab::mistake("bilateral-not-normalised", "the weighted sum is not divided by the sum of the weights",
                                        evidence + format(" = %d of 16 taps: divide by the weights' sum, not by 16", same * 4));
                return evidence + " (weight taps by depth)";
            }
        return "";
    });
    g.check(2, "a step of two sigmas (10 cm) is blurred across only by the Gaussian's small weight", [&]() -> std::string {
        ImageRGBA32F pos(16, 8);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 16; ++x) pos.at(x, y) = glm::vec4(0.0f, 0.0f, x < 8 ? -2.0f : -2.1f, 1.0f);
        const float v = shaders::blur_bilateral4(8, 4, step_ao, pos, 0.05f), box = shaders::blur_box4(8, 4, step_ao);
        // Taps two sigmas away weigh exp(-2) ~ 0.14 of the pixel's own depth: far less bleeding than the box blur's.
        if (v > 0.8f && v < 0.95f) return "";
        const std::string evidence = format("pixel (8, 4), just past a 10 cm step with sigma 5 cm: %.3f (the box blur gives %.3f)", v, box);
        if (normalised && std::fabs(v - box) < 0.01f)
            return lab::mistake("sigma-ignored", "depth differences are not measured in units of sigma",
                                evidence + ": the weight must fall with (dz / sigma)^2, so 10 cm is far here and 4 m is far anywhere");
        return evidence;
    });
    g.check(1, "on one flat surface the depth-aware blur is the box blur", [&]() -> std::string {
        ImageRGBA32F flat(12, 12, glm::vec4(0, 0, -2, 1));
        ImageR32F noise(12, 12);
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) noise.at(x, y) = static_cast<float>((x * 5 + y * 3) % 7) / 7.0f;
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x)
                if (std::fabs(shaders::blur_bilateral4(x, y, noise, flat, 0.05f) - shaders::blur_box4(x, y, noise)) > 1e-5f)
                    return format("pixel (%d, %d) differs from the box blur on a flat surface", x, y);
        return "";
    });
    g.check(1, "background taps weigh nothing, and a background pixel keeps its value", [&]() -> std::string {
        ImageRGBA32F pos(8, 8, glm::vec4(0, 0, -2, 1));
        ImageR32F ao(8, 8, 0.5f);
        for (int y = 0; y < 8; ++y) pos.at(0, y).w = 0.0f, ao.at(0, y) = 0.0f, pos.at(1, y).w = 0.0f, ao.at(1, y) = 0.0f;
        if (std::fabs(shaders::blur_bilateral4(2, 4, ao, pos, 0.05f) - 0.5f) > 1e-5f && !normalised)
            return format("background taps changed a covered pixel (%.3f, expected 0.5)", shaders::blur_bilateral4(2, 4, ao, pos, 0.05f));
        if (std::fabs(shaders::blur_bilateral4(2, 4, ao, pos, 0.05f) - 0.5f) > 1e-5f)
            return lab::mistake("background-counts", "background taps are weighed like surface taps",
                                format("pixel (2, 4) next to background (AO 0 there) went from 0.5 to %.3f: a tap where position.w == 0 "
                                       "has nothing to blur and must weigh 0", shaders::blur_bilateral4(2, 4, ao, pos, 0.05f)));
        if (shaders::blur_bilateral4(0, 4, ao, pos, 0.05f) != 0.0f) return "a background pixel did not keep its own value";
        return "";
    });

    // Golden images: the Cornell box's raw AO (computed by the reference SSAO) blurred both ways.
    const lab::FloatImage pos_f = g.input("position", [] { return lab::to_float_image(*lab::cornell_gbuffer().buffers.position); });
    const lab::FloatImage raw_f = g.input("ao_raw", [] {
        RenderSettings s = lab::cornell_settings();
        s.outputs = {"ssao"};
        return lab::to_float_image(*render_frame(make_cornell_box(), s).buffers.ssao);
    });
    const ImageRGBA32F position = lab::to_rgba32f(pos_f);
    const ImageR32F raw = lab::to_r32f(raw_f);
    g.compare(3, "Cornell box: box-blurred AO equals the reference",
              lab::to_float_image(apply(raw, [&](int x, int y) { return shaders::blur_box4(x, y, raw); })), "ao_box4", 1e-4f);
    g.compare(2, "Cornell box: depth-aware blurred AO equals the reference",
              lab::to_float_image(apply(raw, [&](int x, int y) { return shaders::blur_bilateral4(x, y, raw, position, 0.05f); })),
              "ao_bilateral", 1e-4f);
    return g.finish();
}
