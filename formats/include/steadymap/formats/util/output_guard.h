#pragma once
// The one output guard: a command never writes over what it reads, and names read from data files
// never leave the folder they are joined to. Every command that writes calls it (the CLI tags its
// options as inputs and outputs, apps/output_roles.h; jobs that write files they name themselves,
// such as the experiment's per-traversal results, check the names with safe_name_component).
#include <string>
#include <vector>

namespace steadymap {

/// What a command reads: files (maps, trajectories, configs) and folders whose contents it reads
/// (traversals, sequences, label folders, data sets). Each path as the user gave it.
struct CommandInputs {
  std::vector<std::string> files;
  std::vector<std::string> folders;
};

/// Throws InputError (naming `option`, the output and the input) when `output` would overwrite or
/// lie among what the command reads: the same file as an input (by device and inode, so through
/// symlinks and hard links), an input folder itself, or a path inside an input folder (also when
/// reached through a symlink). An output that does not exist yet is checked by its resolved
/// folder. Special files (devices, FIFOs) are never inputs' copies and pass: writers write through
/// them (atomic_file.h).
/// `inputs_are` names what `inputs` are in the message ("input"; "output of --log" when one output
/// is checked against the command's other outputs).
void refuse_output_over_inputs(const std::string& output, const std::string& option, const CommandInputs& inputs,
                               const std::string& inputs_are = "input");

/// Throws InputError when `name`, read from a data file (`where` says which file and key), cannot be
/// used as one path component inside an output folder: empty, ".", "..", holding '/', '\\', a NUL or
/// a control byte, or longer than 200 bytes. Returns the name.
const std::string& safe_name_component(const std::string& name, const std::string& where);

}  // namespace steadymap
