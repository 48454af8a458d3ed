// A student-style edit of shaders_cpp/ssao.cpp (one row of the AO forced to 0.25: see
// tests/CMakeLists.txt, which builds this test against the edited copy of the file instead
// of the real one) shows in the default multi-threaded render, on the lanes, exactly as it
// does one pixel at a time. Before one source per shader, the lanes ran a transcription of
// the shader and such an edit could go unseen.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"
#include "simd/isa.hpp"

namespace tessera {
namespace {

constexpr int kEditedRow = 17;

TEST(EditedShader, OneEditedRowShowsOnEveryPath) {
    RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.threads = 2;  // the default render: worker threads, so the lanes
    s.outputs = {"ssao", "position"};
    const Scene scene = make_cornell_box();
    for (const bool scalar : {false, true}) {
        s.scalar_shaders = scalar;
        const FrameResult f = render_frame(scene, s);
        EXPECT_EQ(f.report.shader_path("ssao"), scalar ? "scalar" : simd::isa_name(simd::available_isas().front()));
        const ImageR32F& ao = *f.buffers.ssao;
        const ImageRGBA32F& position = *f.buffers.position;
        // The shader runs where a surface was drawn (ssao_shade); background stays unoccluded
        // on every path, even in an invocation whose other lanes run the edited shader.
        int other_rows_at_edit_value = 0, edited_surface = 0, edited_background = 0;
        for (int y = 0; y < ao.height(); ++y) {
            bool all = true;
            int surface = 0;
            for (int x = 0; x < ao.width(); ++x) {
                const bool covered = position.at(x, y).w != 0.0f;
                if (!covered) {
                    EXPECT_EQ(ao.at(x, y), 1.0f) << "background pixel (" << x << ", " << y << ") on the " << (scalar ? "scalar" : "lane") << " path";
                    edited_background += y == kEditedRow;
                    continue;
                }
                ++surface;
                if (y == kEditedRow) {
                    EXPECT_EQ(ao.at(x, y), 0.25f) << "pixel (" << x << ", " << y << ") on the " << (scalar ? "scalar" : "lane") << " path";
                    ++edited_surface;
                }
                all = all && ao.at(x, y) == 0.25f;
            }
            if (y != kEditedRow) other_rows_at_edit_value += all && surface > 0;
        }
        EXPECT_GT(edited_surface, s.width / 2) << "the edited row crosses the box";
        EXPECT_GT(edited_background, 0) << "and background on both sides";
        EXPECT_EQ(other_rows_at_edit_value, 0) << "only the edited row changed";
    }
}

}  // namespace
}  // namespace tessera
