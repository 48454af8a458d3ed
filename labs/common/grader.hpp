#pragma once
// What every lab grader shares: named checks with points and a specific message on failure,
// comparisons with the reference's expected images (writing a diff image where they differ),
// and the score. Property checks come first in each grader (they say what is wrong); the
// golden-image comparisons second (they say how much).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/float_image.hpp"
#include "core/image.hpp"
#include "grade_report.hpp"

namespace tessera::lab {

using tessera::FloatImage;

FloatImage to_float_image(const ImageR32F& img);
FloatImage to_float_image(const ImageRGB32F& img);
FloatImage to_float_image(const ImageRGBA32F& img);
ImageR32F to_r32f(const FloatImage& img, int channel = 0);
ImageRGB32F to_rgb32f(const FloatImage& img);
ImageRGBA32F to_rgba32f(const FloatImage& img);

class Grader {
public:
    // Reads --out DIR (default out/<lab>), --expected DIR (default labs/<lab>/expected),
    // --write-expected (the solution grader regenerates the expected files instead),
    // --format text|json|gradescope|github|prairielearn and --results FILE (where a JSON
    // format is written; rewritten after every check, so a crash leaves the checks that ran),
    // and --check N.K (run only check K of lab N; the exit status says whether it passed:
    // GitHub Classroom's one step per check).
    Grader(std::string lab, std::string title, int argc, char** argv);

    // A check worth `points`: `check` returns "" when it passes, else what is wrong. An
    // exception thrown by the student's code fails the check with its message.
    void check(int points, const std::string& what, const std::function<std::string()>& check);

    // The reference's image `name` (an .exr in the expected folder) against `got`: it passes
    // when at most `max_fraction` of the pixels differ by more than `tolerance` in some channel
    // (analysis::image_difference). `got` is written to the out folder as NAME.exr and listed
    // in its compared.json with the rule, for `tessera view --lab` to show; on a failure the
    // difference picture too (NAME_diff.png). With --write-expected, `got` becomes the
    // expected image.
    void compare(int points, const std::string& what, const FloatImage& got, const std::string& name, float tolerance,
                 float max_fraction = 0.0f);

    // An expected image, for inputs (the stage's inputs come from files, never from another
    // lab's code, so a lab can be graded before the others are done). With --write-expected,
    // `make` computes it and it is written first.
    FloatImage input(const std::string& name, const std::function<FloatImage()>& make);

    // A known mistake (labs/<lab>/mistakes.md) that `detect` looks for: it returns the evidence
    // (a pixel, a value, an image written to out_dir()), or "" when the submission does not
    // show the mistake. Found, it is printed as "likely mistake: <description> [mistake: <id>]"
    // with the evidence. Diagnoses earn no points (the checks do); they say which rule broke.
    void diagnose(const std::string& id, const std::string& description, const std::function<std::string()>& detect);

    bool writing_expected() const { return write_expected_; }
    const std::filesystem::path& out_dir() const { return out_; }

    // Prints the score; the exit status: 0 when every check passed, 1 otherwise.
    int finish();

private:
    void write_results() const;
    void write_compared() const;

    std::string lab_;
    std::filesystem::path out_, expected_, results_;
    bool write_expected_ = false;
    std::string format_ = "text", only_;
    int numbered_ = 0;  // checks seen so far, for their numbers N.K
    GradeReport report_;
    struct Compared {
        std::string name, what, check;
        int points;
        float tolerance, max_fraction;
    };
    std::vector<Compared> compared_;  // the golden-image checks run so far (out/compared.json)
    double started_ = 0.0;
};

// A check's failure message that names a known mistake: "<description> [mistake: <id>]: <evidence>".
std::string mistake(const std::string& id, const std::string& description, const std::string& evidence = "");

// printf-style formatting for messages.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace tessera::lab
