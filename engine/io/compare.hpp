#pragma once
// Image comparison for golden-image tests, on OpenImageIO's ImageBufAlgo::compare, with
// idiff's pass/fail rules: a pixel "fails" when some channel differs by more than
// fail_threshold; the images match when at most fail_percent % of pixels fail and none
// differs by more than hard_fail.
#include <optional>
#include <string>

namespace tessera::io {

struct CompareOptions {
    float fail_threshold = 1e-6f;
    float fail_percent = 0.0f;
    float hard_fail = 1e30f;
    std::optional<std::string> diff_image;  // |A - B| scaled so the largest difference is white
};

struct CompareResult {
    double mean_error = 0, rms_error = 0, psnr = 0, max_error = 0;
    int max_x = 0, max_y = 0, max_c = 0;
    long long pixels = 0;
    long long failed_pixels = 0;
    bool match = false;
    std::string summary() const;
};

// Throws InputError if a file cannot be read or the two images differ in size or channels.
CompareResult compare_images(const std::string& a, const std::string& b, const CompareOptions& options);

}  // namespace tessera::io
