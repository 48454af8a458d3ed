#pragma once
// The whole `tessera` command line as a function, so that a test harness can fork it without
// paying the process start-up (about 0.5 s, nearly all of it the dynamic loader binding the
// ~260 libraries Debian's OpenImageIO links) once per case: tests/reliability/run_corpus.cpp.

namespace tessera::cli {

// Parses argv and runs the subcommand; returns the process exit status (commands.hpp).
int run(int argc, char** argv);

}  // namespace tessera::cli
