#pragma once
// Usage errors (CLI11's parse errors: an unknown flag, a missing argument, a bad number) exit 2 like
// every other bad input, with the error and the usage line of the command that was being parsed.
#include <CLI/CLI.hpp>

namespace steadymap::cli {

/// --help and --version exit 0 (their text printed); any other parse error prints its message and
/// the usage line to stderr and gives 2.
int usage_exit(CLI::App& app, const CLI::ParseError& error);

}  // namespace steadymap::cli
