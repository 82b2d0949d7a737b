#pragma once
// -q/--quiet on every command. Commands with their own (build, localize, simulate, experiment) keep
// it (no progress display); every other command gets one that silences its standard output, so only
// errors (stderr) and the exit status remain (e.g. `steadymap diff -q A B` like `cmp -s`). The
// silencing starts once the command line parsed: `-q --help` prints the help.
#include <functional>

#include <CLI/CLI.hpp>

namespace steadymap::cli {

/// Adds the flag to every subcommand (recursively) that has no --quiet yet, and returns what the root
/// app's parse-complete callback must call (it silences stdout when one was given). Call after
/// registering the commands.
std::function<void()> add_quiet_flags(CLI::App& app);

}  // namespace steadymap::cli
