// tessera: the command-line front end. See README.md for the commands, cli/run.cpp for the
// dispatch.
#include "cli/run.hpp"

int main(int argc, char** argv) { return tessera::cli::run(argc, argv); }
