#pragma once
// The `tessera` subcommands. Each registers its options on the CLI11 app and returns the
// function that runs it; the function returns the process exit status.
#include <functional>

#include <CLI/CLI.hpp>

namespace tessera::cli {

using Command = std::function<int()>;

Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_reference_ao_command(CLI::App& app);
Command add_pathtrace_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_filter_sweep_command(CLI::App& app);
Command add_trace_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_growth_command(CLI::App& app);
Command add_view_command(CLI::App& app);

// Exit statuses: 0 success / images match, 1 images differ, 2 bad input or usage.
constexpr int kExitDiffer = 1;
constexpr int kExitBadInput = 2;

}  // namespace tessera::cli
