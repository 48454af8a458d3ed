#include "grader.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "analysis/image_difference.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/image_io.hpp"

namespace tessera::lab {
namespace {

FloatImage read_exr(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no expected image (run scripts/lab.sh expected)");
    return io::read_float_image(path);
}

template <class T, int N>
FloatImage from(const Image<T>& img, const float* (*texel)(const T&)) {
    FloatImage out{img.width(), img.height(), N, {}};
    out.data.reserve(img.texels().size() * N);
    for (const T& t : img.texels())
        for (int c = 0; c < N; ++c) out.data.push_back(texel(t)[c]);
    return out;
}

double now_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "lab03_ssao" -> "3".
std::string lab_number(const std::string& lab) {
    std::size_t i = 3;
    while (i < lab.size() && lab[i] == '0') ++i;
    std::size_t j = i;
    while (j < lab.size() && std::isdigit(static_cast<unsigned char>(lab[j]))) ++j;
    return lab.substr(i, j - i);
}

}  // namespace

std::string format(const char* fmt, ...) {
    char buf[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

FloatImage to_float_image(const ImageR32F& img) {
    return from<float, 1>(img, [](const float& v) -> const float* { return &v; });
}
FloatImage to_float_image(const ImageRGB32F& img) {
    return from<glm::vec3, 3>(img, [](const glm::vec3& v) -> const float* { return &v.x; });
}
FloatImage to_float_image(const ImageRGBA32F& img) {
    return from<glm::vec4, 4>(img, [](const glm::vec4& v) -> const float* { return &v.x; });
}
ImageR32F to_r32f(const FloatImage& f, int channel) {
    ImageR32F out(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) out.at(x, y) = f.at(x, y, channel);
    return out;
}
ImageRGB32F to_rgb32f(const FloatImage& f) {
    ImageRGB32F out(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) out.at(x, y) = glm::vec3(f.at(x, y, 0), f.at(x, y, 1), f.at(x, y, 2));
    return out;
}
ImageRGBA32F to_rgba32f(const FloatImage& f) {
    ImageRGBA32F out(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) out.at(x, y) = glm::vec4(f.at(x, y, 0), f.at(x, y, 1), f.at(x, y, 2), f.at(x, y, 3));
    return out;
}

Grader::Grader(std::string lab, std::string title, int argc, char** argv)
    : lab_(std::move(lab)), out_("out/" + lab_), expected_("labs/" + lab_ + "/expected") {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) out_ = argv[++i];
        else if (a == "--expected" && i + 1 < argc) expected_ = argv[++i];
        else if (a == "--write-expected") write_expected_ = true;
        else if (a == "--format" && i + 1 < argc && is_report_format(argv[i + 1])) format_ = argv[++i];
        else if (a == "--results" && i + 1 < argc) results_ = argv[++i];
        else if (a == "--check" && i + 1 < argc) only_ = argv[++i];
        else {
            std::fprintf(stderr,
                         "usage: %s [--out DIR] [--expected DIR] [--write-expected]\n"
                         "       [--format text|json|gradescope|github|prairielearn] [--results FILE] [--check N.K]\n",
                         argv[0]);
            std::exit(2);
        }
    }
    if (results_.empty()) results_ = out_ / (format_ == "github" ? "classroom.json" : "results.json");
    std::filesystem::create_directories(out_);
    if (format_ != "text") std::filesystem::create_directories(std::filesystem::absolute(results_).parent_path());
    if (write_expected_) std::filesystem::create_directories(expected_);
    io::configure_image_library();
    report_.lab = lab_;
    report_.title = title;
    started_ = now_seconds();
    std::printf("%s: %s\n", lab_.c_str(), title.c_str());
    write_results();
}

void Grader::write_results() const {
    if (format_ == "text") return;
    GradeReport r = report_;
    r.seconds = now_seconds() - started_;
    io::write_text_atomically(results_, render_report(r, format_));
}

void Grader::check(int points, const std::string& what, const std::function<std::string()>& fn) {
    const std::string number = lab_number(lab_) + "." + std::to_string(++numbered_);
    if (!only_.empty() && only_ != number) return;
    std::string failure;
    try {
        failure = fn();
    } catch (const std::exception& e) {
        failure = std::string("threw: ") + e.what();
    }
    std::printf("  [%s] %2d/%-2d %s%s%s\n", failure.empty() ? "PASS" : "FAIL", failure.empty() ? points : 0, points,
                what.c_str(), failure.empty() ? "" : "\n              ", failure.c_str());
    std::fflush(stdout);
    report_.checks.push_back({number, what, points, failure.empty() ? points : 0, failure});
    write_results();
}

std::string mistake(const std::string& id, const std::string& description, const std::string& evidence) {
    return description + " [mistake: " + id + "]" + (evidence.empty() ? "" : ": " + evidence);
}

void Grader::diagnose(const std::string& id, const std::string& description, const std::function<std::string()>& detect) {
    std::string evidence;
    try {
        evidence = detect();
    } catch (const std::exception&) {
        return;  // a submission that throws is reported by the checks
    }
    if (evidence.empty()) return;
    std::printf("  likely mistake: %s\n              %s\n", mistake(id, description).c_str(), evidence.c_str());
    std::fflush(stdout);
    report_.mistakes.push_back({id, description, evidence});
    write_results();
}

FloatImage Grader::input(const std::string& name, const std::function<FloatImage()>& make) {
    const auto path = expected_ / (name + ".exr");
    if (write_expected_) io::write_exr(path, make());
    return read_exr(path);
}

void Grader::compare(int points, const std::string& what, const FloatImage& got, const std::string& name, float tolerance,
                     float max_fraction) {
    const auto path = expected_ / (name + ".exr");
    if (write_expected_) io::write_exr(path, got);
    const std::size_t before = report_.checks.size();
    check(points, what, [&]() -> std::string {
        io::write_exr(out_ / (name + ".exr"), got);  // yours, for tessera view --lab
        analysis::ImageDifference d;
        try {
            d = analysis::image_difference(got, read_exr(path), tolerance);
        } catch (const InputError& e) {  // another size or channel count
            return name + ": " + e.what();
        }
        if (d.fraction() <= max_fraction) return "";
        const auto diff_path = out_ / (name + "_diff.png");
        io::write_png(diff_path, analysis::difference_picture(d, false));
        return name + " differs from the reference " + d.summary() + "; see " + diff_path.string();
    });
    if (report_.checks.size() == before) return;  // not run (--check picked another)
    const CheckResult& c = report_.checks.back();
    compared_.push_back({name, what, c.number, points, tolerance, max_fraction});
    write_compared();
}

// The golden-image checks of this grade, for tessera view --lab (live/lab_view.cpp): each
// image's name (yours is NAME.exr here, the reference's in the expected folder) and the rule
// it was graded by.
void Grader::write_compared() const {
    nlohmann::json images = nlohmann::json::array();
    for (const Compared& c : compared_)
        images.push_back({{"name", c.name}, {"what", c.what}, {"check", c.check}, {"points", c.points}, {"tolerance", c.tolerance},
                          {"max_fraction", c.max_fraction}});
    const nlohmann::json doc = {{"lab", lab_},
                                {"expected", std::filesystem::absolute(expected_).lexically_normal().string()},
                                {"images", images}};
    io::write_text_atomically(out_ / "compared.json", doc.dump(2) + "\n");
}

int Grader::finish() {
    if (!only_.empty() && report_.checks.empty()) {
        std::fprintf(stderr, "%s has no check %s (checks %s.1 to %s.%d)\n", lab_.c_str(), only_.c_str(),
                     lab_number(lab_).c_str(), lab_number(lab_).c_str(), numbered_);
        return 2;
    }
    const bool all_passed = std::all_of(report_.checks.begin(), report_.checks.end(),
                                        [](const CheckResult& c) { return c.output.empty(); });
    std::printf("score: %d/%d%s\n", earned_points(report_), possible_points(report_), all_passed ? " -- every check passed" : "");
    report_.finished = true;
    write_results();
    if (format_ != "text") std::printf("results (%s): %s\n", format_.c_str(), results_.string().c_str());
    return all_passed ? 0 : 1;
}

}  // namespace tessera::lab
