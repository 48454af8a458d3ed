#include "live/lab_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/image_io.hpp"

namespace tessera::live {
namespace fs = std::filesystem;
namespace {

// The range shown from black to white: [0, 1] as it is where the reference's values all lie
// in it (AO, albedo, a coverage mask), else the reference's own range (view-space positions,
// a kernel's signed offsets, HDR light), so yours is seen on the reference's scale and an
// equal value is an equal colour.
void display_range(LabImage& img) {
    float lo = INFINITY, hi = -INFINITY;
    for (float v : img.reference.data)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(lo < hi) || (lo >= 0.0f && hi <= 1.0f)) lo = 0.0f, hi = 1.0f;
    img.lo = lo, img.hi = hi;
}

std::uint8_t shade(float v, float lo, float hi) {
    return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp((v - lo) / (hi - lo), 0.0f, 1.0f)));
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

const char* lab_show_name(LabShow s) {
    switch (s) {
        case LabShow::Yours: return "yours";
        case LabShow::Reference: return "reference";
        case LabShow::Difference: return "difference";
    }
    return "?";
}

std::string LabImage::summary() const {
    char rule[96];
    std::snprintf(rule, sizeof rule, "; check %s allows %g %%: %s", check.c_str(), 100.0 * static_cast<double>(max_fraction),
                  passes() ? "PASS" : "FAIL");
    return name + " differs from the reference " + difference.summary() + rule;
}

ImageRGBA8 LabImage::picture(LabShow show, bool normalised) const {
    if (show == LabShow::Difference) return analysis::difference_picture(difference, normalised);
    const FloatImage& img = show == LabShow::Yours ? yours : reference;
    ImageRGBA8 out(img.width, img.height);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::u8vec4 c(0, 0, 0, 255);
            bool nan = false;
            for (int k = 0; k < std::min(img.channels, 3); ++k) {
                const float v = img.at(x, y, k);
                nan = nan || std::isnan(v);
                c[k] = shade(v, lo, hi);
            }
            if (img.channels == 1) c.g = c.b = c.r;
            if (nan) c = {255, 0, 255, 255};  // magenta: NaN, as no value could be
            out.at(x, y) = c;
        }
    return out;
}

std::string LabImage::value(LabShow show, int x, int y) const {
    char buf[32];
    if (show == LabShow::Difference) {
        std::snprintf(buf, sizeof buf, "%g", static_cast<double>(difference.per_pixel[static_cast<std::size_t>(y) * static_cast<std::size_t>(difference.width) + static_cast<std::size_t>(x)]));
        return buf;
    }
    const FloatImage& img = show == LabShow::Yours ? yours : reference;
    std::string s = img.channels > 1 ? "(" : "";
    for (int k = 0; k < img.channels; ++k) {
        std::snprintf(buf, sizeof buf, "%s%g", k ? ", " : "", static_cast<double>(img.at(x, y, k)));
        s += buf;
    }
    return img.channels > 1 ? s + ")" : s;
}

std::string resolve_lab(const fs::path& labs_dir, const std::string& want) {
    const fs::path list = labs_dir / "labs.txt";
    std::ifstream in(list);
    if (!in) throw InputError(list.string() + ": no lab list here (run tessera view --lab from the repository or kit root, or give --labs DIR)");
    std::string key = want;
    if (!want.empty() && std::all_of(want.begin(), want.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "lab%02d", std::stoi(want));
        key = buf;
    }
    std::string line, names;
    while (std::getline(in, line)) {
        if (line.rfind("lab", 0) != 0) continue;
        const std::string name = line.substr(0, line.find_first_of(" \t"));
        if (name == key || name.rfind(key + "_", 0) == 0) return name;
        names += (names.empty() ? "" : ", ") + name;
    }
    throw InputError("--lab " + want + ": no such lab in " + list.string() + " (" + names + ")");
}

LabView load_lab_view(const fs::path& labs_dir, const std::string& lab, const fs::path& grade_dir) {
    LabView v;
    v.lab = lab;
    v.grade_dir = grade_dir.empty() ? fs::path("out") / lab : grade_dir;
    const fs::path manifest = v.grade_dir / "compared.json";
    if (!fs::exists(manifest))
        throw InputError(manifest.string() + ": no grade of " + lab + " here (scripts/lab.sh view " + lab +
                         " grades it and opens the window; or scripts/lab.sh grade " + lab + " first)");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(read_text(manifest));
        const fs::path expected = doc.at("expected").get<std::string>();
        for (const auto& e : doc.at("images")) {
            LabImage img;
            img.name = e.at("name").get<std::string>();
            img.what = e.at("what").get<std::string>();
            img.check = e.at("check").get<std::string>();
            img.points = e.at("points").get<int>();
            img.tolerance = e.at("tolerance").get<float>();
            img.max_fraction = e.at("max_fraction").get<float>();
            img.yours = io::read_float_image(v.grade_dir / (img.name + ".exr"));
            img.reference = io::read_float_image(expected / (img.name + ".exr"));
            try {
                img.difference = analysis::image_difference(img.yours, img.reference, img.tolerance);
            } catch (const InputError& err) {
                throw InputError(manifest.string() + ": image '" + img.name + "': " + err.what());
            }
            display_range(img);
            v.images.push_back(std::move(img));
        }
    } catch (const nlohmann::json::exception& err) {
        throw InputError(manifest.string() + ": not a grader's compared.json: " + err.what());
    }
    if (v.images.empty()) throw InputError(manifest.string() + ": this grade compared no image (a --check run of one property?)");
    // The file the lab has you write: at its real place in a kit, beside the handout here.
    std::ifstream list(labs_dir / "labs.txt");
    for (std::string line; std::getline(list, line);)
        if (line.rfind(lab, 0) == 0) {
            std::istringstream fields(line);
            std::string name, real;
            fields >> name >> real;
            v.student_file = (fs::exists(labs_dir / "KIT") ? labs_dir / ".." / real : labs_dir / lab / fs::path(real).filename()).lexically_normal();
        }
    std::error_code ec;
    if (!v.student_file.empty() && fs::last_write_time(v.student_file, ec) > fs::last_write_time(manifest) && !ec)
        v.stale = v.student_file.string() + " changed after this grade: grade again to see the change (scripts/lab.sh view " + lab + ")";
    return v;
}

}  // namespace tessera::live
