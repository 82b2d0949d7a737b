#pragma once
// What each option of a command reads or writes. Options are tagged where they are declared; once
// the command line parsed, and before any command runs, every output the user named is checked
// against every input (formats/util/output_guard.h): a command never writes over what it reads, nor into
// a folder it reads, and two file outputs of one command are never the same file.
#include <CLI/CLI.hpp>

namespace steadymap::cli {

/// The option names files the command reads (maps, trajectories, configs), or a folder read as a
/// whole (a data set): an output must not be it. Values that are no path (`--poses gt`) name
/// nothing that exists and pass.
CLI::Option* reads(CLI::Option* option);
/// The option names folders whose contents the command reads (traversals, sequences, label and
/// extrinsics folders): an output must be neither the folder nor inside it.
CLI::Option* reads_folder(CLI::Option* option);
/// The option names a file the command writes (no two such outputs of a command may be one file).
CLI::Option* writes(CLI::Option* option);
/// The option names a folder the command writes files into (other outputs may lie inside it).
CLI::Option* writes_folder(CLI::Option* option);

/// Throws InputError when an output of the parsed subcommand (of `app`, recursively) is one of its
/// inputs or lies inside an input folder, or two of its outputs are one file. The root app's
/// parse-complete callback calls it.
void check_outputs_against_inputs(const CLI::App& app);

}  // namespace steadymap::cli
