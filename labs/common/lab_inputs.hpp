#pragma once
// The frames the graders feed the student's stage: rendered by the reference solution when the
// expected files are written (scripts/lab.sh expected), read back from them when grading.
#include "grader.hpp"
#include "pipeline/renderer.hpp"
#include "scene/cornell.hpp"

namespace tessera::lab {

inline RenderSettings cornell_settings() {
    RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.threads = 2;
    return s;
}

// The Cornell box's G-buffer (position, normal, albedo) at 96x72.
inline FrameResult cornell_gbuffer() {
    RenderSettings s = cornell_settings();
    s.ssao.enabled = false;
    s.outputs = {"position", "normal", "albedo"};
    return render_frame(make_cornell_box(), s);
}

inline FloatImage albedo_image(const ImageRGBA8& albedo) {
    ImageRGBA32F out(albedo.width(), albedo.height());
    for (int y = 0; y < albedo.height(); ++y)
        for (int x = 0; x < albedo.width(); ++x) out.at(x, y) = glm::vec4(albedo.at(x, y)) / 255.0f;
    return to_float_image(out);
}

}  // namespace tessera::lab
