// The `rastertruth` command: one CLI11 parser, one file per subcommand (commands.h).
#pragma once

namespace rt {

// Parses, runs the chosen subcommand, prints any error on stderr and returns the exit code (exit_codes.h).
int run_cli(int argc, char** argv);

} // namespace rt
