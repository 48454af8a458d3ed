// Lab mode's images (live/lab_view.hpp) and the difference measure the graders share with it
// (analysis/image_difference.hpp): a grade is read back with the figures the grader printed,
// pictures keep yours and the reference on one scale, and a missing or stale grade says so.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "analysis/image_difference.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"
#include "live/lab_view.hpp"

namespace tessera::live {
namespace {
namespace fs = std::filesystem;

FloatImage image(int w, int h, int c, std::vector<float> data) { return FloatImage{w, h, c, std::move(data)}; }

void write_text(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

// A lab folder with labs.txt, one lab's expected image and a grade of it, under a fresh temporary folder.
struct LabFixture {
    fs::path root = fs::temp_directory_path() / ("tessera_lab_view_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::path labs = root / "labs", grade = root / "grade";
    LabFixture() {
        fs::remove_all(root);
        write_text(labs / "labs.txt", "# lab  file\nlab03_ssao  shaders_cpp/ssao.cpp\nlab04_blur  shaders_cpp/blur.cpp\n");
        write_text(labs / "lab03_ssao" / "ssao.cpp", "// the starter\n");
        fs::create_directories(labs / "lab03_ssao" / "expected");
        fs::create_directories(grade);
        // 2x2 AO: yours is off by 0.5 at pixel (1, 0), by 0.005 at (0, 1).
        io::write_exr(labs / "lab03_ssao" / "expected" / "ao.exr", image(2, 2, 1, {1.0f, 0.5f, 0.25f, 0.0f}));
        io::write_exr(grade / "ao.exr", image(2, 2, 1, {1.0f, 1.0f, 0.255f, 0.0f}));
        write_text(grade / "compared.json", R"({"lab": "lab03_ssao", "expected": ")" + (labs / "lab03_ssao" / "expected").string() +
                                                R"(", "images": [{"name": "ao", "what": "AO equals the reference", "check": "3.11",
                                                "points": 6, "tolerance": 0.01, "max_fraction": 0.005}]})");
    }
    ~LabFixture() { fs::remove_all(root); }
};

TEST(ImageDifference, CountsPixelsOverTheToleranceAndFindsTheWorst) {
    const auto d = analysis::image_difference(image(2, 1, 2, {0, 0, 1, 1.5f}), image(2, 1, 2, {0, 0.05f, 1, 1}), 0.1f);
    EXPECT_EQ(d.over, 1u);
    EXPECT_FLOAT_EQ(d.worst, 0.5f);
    EXPECT_EQ(d.worst_x, 1);
    EXPECT_EQ(d.summary(), "on 50.0 % of pixels by more than 0.1 (worst 0.5 at pixel 1,0)");
}

TEST(ImageDifference, ANaNIsAlwaysADifference) {
    const auto d = analysis::image_difference(image(1, 1, 1, {NAN}), image(1, 1, 1, {0.0f}), 1e30f);
    EXPECT_EQ(d.over, 1u);
    EXPECT_TRUE(std::isinf(d.worst));
    EXPECT_EQ(analysis::difference_picture(d, true).at(0, 0), glm::u8vec4(255, 255, 255, 255));
}

TEST(ImageDifference, RefusesImagesOfAnotherSize) {
    EXPECT_THROW(analysis::image_difference(image(2, 1, 1, {0, 0}), image(1, 2, 1, {0, 0}), 0.1f), InputError);
}

TEST(LabView, ResolvesALabByNumberShortNameOrFolder) {
    LabFixture f;
    EXPECT_EQ(resolve_lab(f.labs, "3"), "lab03_ssao");
    EXPECT_EQ(resolve_lab(f.labs, "lab04"), "lab04_blur");
    EXPECT_EQ(resolve_lab(f.labs, "lab03_ssao"), "lab03_ssao");
    try {
        resolve_lab(f.labs, "9");
        FAIL() << "lab 9 was found";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lab03_ssao, lab04_blur"), std::string::npos) << e.what();
    }
}

TEST(LabView, ReadsAGradeWithTheGradersFigures) {
    LabFixture f;
    const LabView v = load_lab_view(f.labs, "lab03_ssao", f.grade);
    ASSERT_EQ(v.images.size(), 1u);
    const LabImage& img = v.images[0];
    EXPECT_EQ(img.check, "3.11");
    EXPECT_EQ(img.difference.over, 1u);  // 0.005 is within the tolerance, 0.5 is not
    EXPECT_FALSE(img.passes());          // 25 % of the pixels against 0.5 % allowed
    EXPECT_EQ(img.summary(), "ao differs from the reference on 25.0 % of pixels by more than 0.01 (worst 0.5 at pixel 1,0); check 3.11 allows 0.5 %: FAIL");
    // Values in [0, 1] are shown as they are, yours and the reference on the same scale.
    EXPECT_EQ(img.picture(LabShow::Reference, false).at(1, 0), glm::u8vec4(128, 128, 128, 255));
    EXPECT_EQ(img.picture(LabShow::Yours, false).at(1, 0), glm::u8vec4(255, 255, 255, 255));
    EXPECT_EQ(img.value(LabShow::Difference, 1, 0), "0.5");
    // The difference picture is the grader's.
    const ImageRGBA8 graded = img.picture(LabShow::Difference, false), mine = analysis::difference_picture(img.difference, false);
    EXPECT_EQ(graded.texels(), mine.texels());
    EXPECT_EQ(graded.at(1, 0), glm::u8vec4(255, 0, 0, 255));  // 50x the tolerance: red
}

TEST(LabView, SignedValuesAreShownOnTheReferencesRange) {
    LabFixture f;
    io::write_exr(f.labs / "lab03_ssao" / "expected" / "ao.exr", image(2, 2, 1, {-2.0f, 2.0f, 0.0f, NAN}));
    io::write_exr(f.grade / "ao.exr", image(2, 2, 1, {-2.0f, 2.0f, 0.0f, 0.0f}));
    const LabImage img = load_lab_view(f.labs, "lab03_ssao", f.grade).images[0];
    EXPECT_FLOAT_EQ(img.lo, -2.0f);
    EXPECT_FLOAT_EQ(img.hi, 2.0f);
    const ImageRGBA8 ref = img.picture(LabShow::Reference, false);
    EXPECT_EQ(ref.at(0, 0).r, 0);
    EXPECT_EQ(ref.at(1, 0).r, 255);
    EXPECT_EQ(ref.at(0, 1).r, 128);
    EXPECT_EQ(ref.at(1, 1), glm::u8vec4(255, 0, 255, 255));  // NaN
}

TEST(LabView, AMissingGradeIsRefusedNamingTheFile) {
    LabFixture f;
    try {
        load_lab_view(f.labs, "lab03_ssao", f.root / "nowhere");
        FAIL() << "a grade that does not exist was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nowhere/compared.json"), std::string::npos) << e.what();
    }
    fs::remove(f.grade / "ao.exr");
    EXPECT_THROW(load_lab_view(f.labs, "lab03_ssao", f.grade), InputError);
}

TEST(LabView, SaysWhenYourFileChangedAfterTheGrade) {
    LabFixture f;
    EXPECT_EQ(load_lab_view(f.labs, "lab03_ssao", f.grade).stale, "");
    const auto later = fs::last_write_time(f.grade / "compared.json") + std::chrono::seconds(5);
    fs::last_write_time(f.labs / "lab03_ssao" / "ssao.cpp", later);
    EXPECT_NE(load_lab_view(f.labs, "lab03_ssao", f.grade).stale.find("ssao.cpp changed after this grade"), std::string::npos);
}

}  // namespace
}  // namespace tessera::live
