#pragma once
// Usage errors (CLI11's parse errors: an unknown flag, a missing argument, a bad number) exit 2 like
// every other bad input, with the error and the usage line of the command that was being parsed.
#include <string>

#include <CLI/CLI.hpp>

namespace steadymap::cli {

/// --help and --version exit 0 (their text printed); any other parse error prints its message and
/// the usage line to stderr and gives 2. `first_argument` is argv[1] (or ""): when no subcommand was
/// reached and it is no option, the message names it as an unknown subcommand and lists the known ones.
int usage_exit(CLI::App& app, const CLI::ParseError& error, const std::string& first_argument);

}  // namespace steadymap::cli
