#pragma once
// Lab mode of the live window (`tessera view --lab N`): the images a lab's grader compared,
// yours beside the reference's, with the grader's own measure of their difference. The
// grader writes them (labs/common/grader.cpp: out/<lab>/NAME.exr and compared.json, the
// rule each was graded by); this part reads them back, so what the window shows is what was
// graded, for every lab alike, whether a G-buffer, a kernel or a coverage count. Window-free:
// the panels draw it (live/panels.cpp), the unit tests check it.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/image_difference.hpp"
#include "core/float_image.hpp"
#include "core/image.hpp"

namespace tessera::live {

enum class LabShow { Yours, Reference, Difference };
const char* lab_show_name(LabShow s);  // "yours", "reference", "difference"

struct LabImage {
    std::string name, what, check;  // "ao", "Cornell box: AO equals the reference", "3.11"
    int points = 0;
    float tolerance = 0.0f, max_fraction = 0.0f;
    FloatImage yours, reference;
    analysis::ImageDifference difference;
    float lo = 0.0f, hi = 1.0f;  // the values shown black and white, both images alike

    bool passes() const { return difference.fraction() <= static_cast<double>(max_fraction); }
    // The grader's figure and verdict: "ao differs from the reference on 22.5 % of pixels by
    // more than 0.01 (worst 0.562 at pixel 63,67); check 3.11 allows 0.5 %: FAIL".
    std::string summary() const;
    ImageRGBA8 picture(LabShow show, bool normalised) const;
    std::string value(LabShow show, int x, int y) const;  // as the frame's buffers print theirs
};

struct LabView {
    std::string lab;                     // "lab03_ssao"
    std::filesystem::path grade_dir;     // the grader's --out folder
    std::filesystem::path student_file;  // the file the lab has you write
    std::vector<LabImage> images;
    std::string stale;                   // why the images may be older than your file ("" if not)
};

// The lab named by `want` (a number, "lab03" or the folder name) in `labs_dir`/labs.txt: its
// folder name. Throws InputError naming the labs the file lists when none matches.
std::string resolve_lab(const std::filesystem::path& labs_dir, const std::string& want);

// Reads a grade of `lab` from `grade_dir` (default out/<lab>). Throws InputError naming the
// file and what to run when there is no grade, or an image is missing or unreadable.
LabView load_lab_view(const std::filesystem::path& labs_dir, const std::string& lab, const std::filesystem::path& grade_dir);

}  // namespace tessera::live
