#pragma once
// One function per subcommand: it adds the subcommand to the app, parses nothing itself, and in its
// callback calls the library that does the work. Errors are thrown as InputError and printed by main.
#include <CLI/CLI.hpp>

namespace steadymap::cli {

// inspectors_*.cc
void add_inspect_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);

}  // namespace steadymap::cli
