#pragma once
// A command's arguments as the user gave them, read back from the parsed options: the one source of
// a map's recorded command line (provenance, joined by formats/util/shell_words.h) and of the options a
// plan forwards to its jobs, so the two can never disagree or forget an option.
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace steadymap::cli {

/// Every option of `command` that was given, in declaration order, with its values: a repeated
/// option once per value ("--traversal A --traversal B"), an option of N values per use with them
/// ("--emit slurm DIR"), a flag by its name, a positional by its values alone. Options whose long
/// name (with its dashes, "--output") is in `except` are left out, as are the help flags.
std::vector<std::string> given_arguments(const CLI::App& command, const std::set<std::string>& except = {});

}  // namespace steadymap::cli
