// The vectorised 4x4 box blur (engine/simd/) against the shader it copies
// (shaders_cpp/blur.cpp): bit for bit on every interior pixel, for every instruction set this
// CPU has and image sizes around the lane counts, and through the whole blur pass.
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"
#include "shaders_cpp/blur.hpp"
#include "simd/blur_wide.hpp"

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

TEST(BlurWide, InteriorEqualsTheScalarShaderBitForBit) {
    const int sizes[][2] = {{1, 1}, {3, 3}, {4, 5}, {6, 4}, {7, 9}, {18, 6}, {19, 11}, {33, 5}, {64, 17}, {100, 23}};
    for (simd::Isa isa : simd::available_isas())
        for (const auto& size : sizes) {
            const int w = size[0], h = size[1];
            SCOPED_TRACE(simd::isa_name(isa) + " " + std::to_string(w) + "x" + std::to_string(h));
            const ImageR32F ao = random_ao(w, h, static_cast<std::uint64_t>(w * 131 + h));
            ImageR32F out(w, h, -5.0f);
            simd::box_blur4_interior_rows(isa, ao.data(), w, h, out.data(), 2, h / 2);
            simd::box_blur4_interior_rows(isa, ao.data(), w, h, out.data(), std::max(2, h / 2), h - 1);
            int differing = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const bool interior = x >= 2 && x < w - 1 && y >= 2 && y < h - 1;
                    if (!interior) {
                        EXPECT_EQ(out.at(x, y), -5.0f) << "wrote border pixel (" << x << ", " << y << ")";
                        continue;
                    }
                    const float scalar = shaders::blur_box4(x, y, ao);
                    if (std::memcmp(&scalar, &out.at(x, y), sizeof(float)) != 0 && ++differing <= 5)
                        ADD_FAILURE() << "pixel (" << x << ", " << y << "): scalar " << scalar << ", vectorised " << out.at(x, y);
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
    const FrameResult wide = render_frame(scene, s);
    s.scalar_shaders = true;
    const FrameResult scalar = render_frame(scene, s);
    EXPECT_EQ(wide.report.shader_path("blur"), simd::isa_name(simd::available_isas().front()));
    EXPECT_EQ(scalar.report.shader_path("blur"), "scalar");
    EXPECT_EQ(std::memcmp(wide.buffers.ssao_blur->data(), scalar.buffers.ssao_blur->data(), wide.buffers.ssao_blur->bytes()), 0);
}

}  // namespace
}  // namespace tessera
