// The `tessera` command line: registers every subcommand, parses, and turns errors into exit
// statuses (cli/commands.hpp). See README.md for the commands.
#include <cstdio>
#include <exception>
#include <map>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "core/allocator.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/image_io.hpp"

int tessera::cli::run(int argc, char** argv) {
    CLI::App app{"Tessera: a tile-based software rasterizer for teaching the deferred SSAO pipeline"};
    app.require_subcommand(1);
    tessera::keep_freed_memory_for_reuse();
    tessera::io::configure_image_library();
    tessera::io::remove_temporaries_on_signal();
    std::map<CLI::App*, tessera::cli::Command> commands;
    auto add = [&](tessera::cli::Command cmd) { commands[app.get_subcommands({}).back()] = std::move(cmd); };
    add(tessera::cli::add_render_command(app));
    add(tessera::cli::add_compare_command(app));
    add(tessera::cli::add_reference_ao_command(app));
    add(tessera::cli::add_pathtrace_command(app));
    add(tessera::cli::add_sweep_command(app));
    add(tessera::cli::add_filter_sweep_command(app));
    add(tessera::cli::add_trace_command(app));
    add(tessera::cli::add_bench_command(app));
    add(tessera::cli::add_growth_command(app));
    add(tessera::cli::add_view_command(app));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int status = app.exit(e);
        return status == 0 ? 0 : tessera::cli::kExitBadInput;
    }
    try {
        for (auto& [sub, cmd] : commands)
            if (sub->parsed()) return cmd();
    } catch (const tessera::InputError& e) {
        std::fprintf(stderr, "tessera: error: %s\n", e.what());
        return tessera::cli::kExitBadInput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "tessera: error: out of memory\n");
        return tessera::cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera: internal error: %s\n", e.what());
        return 3;
    }
    return tessera::cli::kExitBadInput;
}
