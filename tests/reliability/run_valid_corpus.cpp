// Loads and renders every asset of the valid corpus (make_valid_corpus.cpp, in the directory
// $TESSERA_VALID_CORPUS) and checks what its MANIFEST.tsv line says: the covered pixels (the
// base asset's exactly, some, or none), the albedo and emission at the centre pixel, and the
// warning it must give (or that it gives none). Every failure names the file and its rule.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "pipeline/renderer.hpp"
#include "scene/gltf_loader.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

struct Entry {
    std::string file, rule, coverage, albedo, emissive, warning;
};

std::vector<Entry> manifest(const fs::path& dir) {
    std::ifstream in(dir / "MANIFEST.tsv");
    std::vector<Entry> out;
    std::string line;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        Entry e;
        std::getline(ss, e.file, '\t');
        std::getline(ss, e.rule, '\t');
        std::getline(ss, e.coverage, '\t');
        std::getline(ss, e.albedo, '\t');
        std::getline(ss, e.emissive, '\t');
        std::getline(ss, e.warning, '\t');
        out.push_back(e);
    }
    return out;
}

std::vector<double> numbers(const std::string& s) {
    std::vector<double> v;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');) v.push_back(std::stod(item));
    return v;
}

constexpr int kSize = 48;

struct Rendered {
    std::vector<char> mask;
    FrameResult frame;
};

Rendered render(const fs::path& file) {
    RenderSettings s;
    s.width = s.height = kSize;
    s.threads = 2;
    s.tile = 16;
    Rendered r{{}, render_frame(load_gltf(file.string()), s)};
    for (const glm::vec4& p : r.frame.buffers.position->texels()) r.mask.push_back(p.w != 0.0f);
    return r;
}

TEST(ValidCorpus, EveryAssetLoadsAndRendersAsItsRuleSays) {
    const char* env = std::getenv("TESSERA_VALID_CORPUS");
    ASSERT_NE(env, nullptr) << "set TESSERA_VALID_CORPUS to the corpus directory (tessera_make_valid_corpus DIR)";
    const fs::path dir(env);
    const std::vector<Entry> entries = manifest(dir);
    ASSERT_GE(entries.size(), 100u) << "the corpus has " << entries.size() << " assets";
    const Rendered base = render(dir / "base.gltf");
    int covered = 0;
    for (char c : base.mask) covered += c;
    ASSERT_GT(covered, kSize * kSize / 8);
    int passed = 0;
    for (const Entry& e : entries) {
        SCOPED_TRACE(e.file + " (" + e.rule + ")");
        testing::internal::CaptureStderr();
        Rendered r;
        try {
            r = render(dir / e.file);
        } catch (const std::exception& ex) {
            testing::internal::GetCapturedStderr();
            ADD_FAILURE() << "refused: " << ex.what();
            continue;
        }
        const std::string err = testing::internal::GetCapturedStderr();
        const int failures_before = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
        int n = 0;
        for (char c : r.mask) n += c;
        if (e.coverage == "same") {
            EXPECT_EQ(r.mask, base.mask) << n << " pixels covered, the base covers " << covered;
        } else if (e.coverage == "some") {
            EXPECT_GT(n, 0);
        } else if (e.coverage == "blended") {
            EXPECT_EQ(n, 0) << "a blended surface is not in the G-buffer";
            int lit = 0;
            for (std::size_t i = 0; i < base.mask.size(); ++i) {
                const glm::vec3 c = r.frame.buffers.lighting->texels()[i];
                lit += base.mask[i] && c.x + c.y + c.z > 0.0f;
            }
            EXPECT_EQ(lit, covered) << "the blend pass lights every pixel the surface covers";
        } else {
            EXPECT_EQ(n, 0);
        }
        const int centre = kSize / 2;
        if (e.albedo != "-") {
            const std::vector<double> want = numbers(e.albedo);
            const glm::u8vec4 got = r.frame.buffers.albedo->at(centre, centre);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[static_cast<std::size_t>(c)], 3.0) << "albedo channel " << c;
        }
        if (e.emissive != "-") {
            ASSERT_TRUE(r.frame.buffers.emissive.has_value()) << "no emissive buffer";
            const std::vector<double> want = numbers(e.emissive);
            const glm::vec3 got = r.frame.buffers.emissive->at(centre, centre);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[static_cast<std::size_t>(c)], 0.01) << "emission channel " << c;
        }
        if (e.warning == "-") {
            EXPECT_EQ(err.find("warning"), std::string::npos) << "unexpected: " << err;
        } else {
            EXPECT_NE(err.find(e.warning), std::string::npos) << "expected a warning with '" << e.warning << "', got: " << err;
        }
        for (const glm::vec3& v : r.frame.buffers.lighting->texels())
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
                ADD_FAILURE() << "non-finite lighting";
                break;
            }
        passed += ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() == failures_before;
    }
    std::printf("%d of %zu valid assets load and render as their rules say\n", passed, entries.size());
}

}  // namespace
}  // namespace tessera
