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
    s.outputs = {"ssao"};
    const Scene scene = make_cornell_box();
    for (const bool scalar : {false, true}) {
        s.scalar_shaders = scalar;
        const FrameResult f = render_frame(scene, s);
        EXPECT_EQ(f.report.shader_path("ssao"), scalar ? "scalar" : simd::isa_name(simd::available_isas().front()));
        const ImageR32F& ao = *f.buffers.ssao;
        int other_rows_at_edit_value = 0;
        for (int y = 0; y < ao.height(); ++y) {
            bool all = true;
            for (int x = 0; x < ao.width(); ++x) {
                if (y == kEditedRow) {
                    EXPECT_EQ(ao.at(x, y), 0.25f) << "pixel (" << x << ", " << y << ") on the " << (scalar ? "scalar" : "lane") << " path";
                }
                all = all && ao.at(x, y) == 0.25f;
            }
            if (y != kEditedRow) other_rows_at_edit_value += all;
        }
        EXPECT_EQ(other_rows_at_edit_value, 0) << "only the edited row changed";
    }
}

}  // namespace
}  // namespace tessera
