// The blur shaders' lane instantiations (shaders_cpp/blur.cpp, box and bilateral) against
// their scalar instantiation: bit for bit on every pixel, borders included, for every
// instruction set this CPU has and image sizes around the lane counts, and through the pass.
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"
#include "shaders_cpp/blur.hpp"
#include "simd/dispatch.hpp"

namespace tessera {
namespace {

ImageR32F random_ao(int w, int h, std::uint64_t seed) {
    Pcg32 rng(seed);
    ImageR32F ao(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ao.at(x, y) = rng.next_float();
    // Values whose sum depends on the order of the additions, so a reordering shows.
    if (w > 6 && h > 6) {
        ao.at(3, 3) = 1e8f;
        ao.at(4, 3) = -1e8f;
        ao.at(5, 5) = std::numeric_limits<float>::denorm_min();
    }
    return ao;
}

// A G-buffer position with holes (background) and depth steps, for the bilateral weights.
ImageRGBA32F random_position(int w, int h, std::uint64_t seed) {
    Pcg32 rng(seed);
    ImageRGBA32F p(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) p.at(x, y) = glm::vec4(0.0f, 0.0f, -1.0f - (x > w / 2 ? 0.2f : 0.0f) - 0.01f * rng.next_float(), rng.next_float() < 0.1f ? 0.0f : 1.0f);
    return p;
}

TEST(BlurWide, EveryPixelEqualsTheScalarShaderBitForBit) {
    const int sizes[][2] = {{1, 1}, {3, 3}, {4, 5}, {6, 4}, {7, 9}, {18, 6}, {19, 11}, {33, 5}, {64, 17}, {100, 23}};
    for (simd::Isa isa : simd::available_isas())
        for (const auto& size : sizes)
            for (const bool bilateral : {false, true}) {
                const int w = size[0], h = size[1];
                SCOPED_TRACE(simd::isa_name(isa) + " " + std::to_string(w) + "x" + std::to_string(h) + (bilateral ? " bilateral" : " box"));
                const ImageR32F ao = random_ao(w, h, static_cast<std::uint64_t>(w * 131 + h));
                const ImageRGBA32F position = random_position(w, h, static_cast<std::uint64_t>(w + h));
                const shaders::BlurInputs in{ao, &position};
                const shaders::BlurUniforms u{bilateral, 0.05f};
                ImageR32F out(w, h, -5.0f);
                simd::with_lane_type(isa, [&]<class Float>() {
                    shaders::blur_block<Float>({0, w, 0, h / 2, 1}, in, u, out);
                    shaders::blur_block<Float>({0, w / 3, h / 2, h, 1}, in, u, out);
                    shaders::blur_block<Float>({w / 3, w, h / 2, h, 1}, in, u, out);
                });
                int differing = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        const float scalar = bilateral ? shaders::blur_bilateral4(x, y, ao, position, 0.05f) : shaders::blur_box4(x, y, ao);
                        if (std::memcmp(&scalar, &out.at(x, y), sizeof(float)) != 0 && ++differing <= 5)
                            ADD_FAILURE() << "pixel (" << x << ", " << y << "): scalar " << scalar << ", lanes " << out.at(x, y);
                    }
                EXPECT_EQ(differing, 0);
            }
}

TEST(BlurWide, ThePassReportsItsPathAndMatchesTheScalarPass) {
    RenderSettings s;
    s.width = 77;
    s.height = 45;
    s.threads = 2;
    s.outputs = {"ssao_blur"};
    const Scene scene = make_cornell_box();
    for (const BlurMode mode : {BlurMode::Box4, BlurMode::Bilateral}) {
        s.blur = mode;
        s.scalar_shaders = false;
        const FrameResult wide = render_frame(scene, s);
        s.scalar_shaders = true;
        const FrameResult scalar = render_frame(scene, s);
        EXPECT_EQ(wide.report.shader_path("blur"), simd::isa_name(simd::available_isas().front()));
        EXPECT_EQ(scalar.report.shader_path("blur"), "scalar");
        EXPECT_EQ(std::memcmp(wide.buffers.ssao_blur->data(), scalar.buffers.ssao_blur->data(), wide.buffers.ssao_blur->bytes()), 0);
    }
}

}  // namespace
}  // namespace tessera
