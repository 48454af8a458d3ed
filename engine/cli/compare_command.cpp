// tessera compare A B: are two images the same within tolerances? (golden-image tests)
#include <cstdio>

#include "cli/commands.hpp"
#include "io/compare.hpp"

namespace tessera::cli {

Command add_compare_command(CLI::App& app) {
    struct Options {
        std::string a, b, diff;
        io::CompareOptions compare;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("compare", "Compare two images (exit 0: match, 1: differ, 2: error)");
    cmd->add_option("a", o->a, "reference image")->required();
    cmd->add_option("b", o->b, "test image")->required();
    cmd->add_option("--fail", o->compare.fail_threshold, "a pixel fails if a channel differs by more than this")
        ->capture_default_str();
    cmd->add_option("--failpercent", o->compare.fail_percent, "allow this percentage of failing pixels")
        ->capture_default_str();
    cmd->add_option("--hardfail", o->compare.hard_fail, "fail if any channel differs by more than this");
    cmd->add_option("--diff", o->diff, "write |A - B| as a PNG");
    return [o] {
        if (!o->diff.empty()) o->compare.diff_image = o->diff;
        const io::CompareResult r = io::compare_images(o->a, o->b, o->compare);
        std::printf("%s\n", r.summary().c_str());
        return r.match ? 0 : kExitDiffer;
    };
}

}  // namespace tessera::cli
