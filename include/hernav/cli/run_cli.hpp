// The `hernav` command line's entry point, apart from the commands' CLI11 declarations
// (cli/cli.hpp), so that main() compiles without parsing CLI11.
#pragma once

namespace hernav::cli {

// Parses the arguments and runs the command. Returns the exit code: 0 success, 1 a failed run
// (the error is printed as one line), 2 a command-line mistake.
int run_cli(int argc, const char* const* argv);

}  // namespace hernav::cli
