#pragma once
// Where two float images differ, by the labs' grading rule: a pixel differs when some channel
// is further than `tolerance` from the reference's (NaN: infinitely far, so it always counts).
// The graders' golden-image checks (labs/common/grader.cpp) and the live window's lab mode
// (live/lab_view.cpp) both measure with this, so the window's figures are the grade's.
#include <cstddef>
#include <string>
#include <vector>

#include "core/float_image.hpp"
#include "core/image.hpp"

namespace tessera::analysis {

struct ImageDifference {
    int width = 0, height = 0;
    float tolerance = 0.0f;
    std::vector<float> per_pixel;  // the largest channel difference at each pixel
    std::size_t over = 0;          // pixels whose difference exceeds the tolerance
    float worst = 0.0f;
    int worst_x = 0, worst_y = 0;

    std::size_t pixels() const { return per_pixel.size(); }
    double fraction() const { return pixels() ? static_cast<double>(over) / static_cast<double>(pixels()) : 0.0; }
    // "on 32.0 % of pixels by more than 0.01 (worst 1 at pixel 55,5)", as the grader reports it.
    std::string summary() const;
};

// `got` and `want` must have the same size and channels (InputError otherwise, naming both).
ImageDifference image_difference(const FloatImage& got, const FloatImage& want, float tolerance);

// The difference as a picture. Graded (normalised = false): black where equal, dark red up to
// the tolerance, then from yellow to red at 4x the tolerance and beyond, so every pixel that
// fails the check is bright. Normalised: grey, white at the worst difference, so the shape of
// small differences shows too.
ImageRGBA8 difference_picture(const ImageDifference& d, bool normalised);

}  // namespace tessera::analysis
