#include "output_roles.h"

#include <map>

#include "steadymap/formats/util/output_guard.h"

namespace steadymap::cli {
namespace {

enum class Role { kReadsFile, kReadsFolder, kWrites, kWritesFolder };

std::map<const CLI::Option*, Role>& roles() {
  static std::map<const CLI::Option*, Role> table;
  return table;
}

CLI::Option* tag(CLI::Option* option, Role role) {
  roles()[option] = role;
  return option;
}

/// "--output" or the positional's name, as the user knows the option.
std::string option_name(const CLI::Option* option) {
  const std::string name = option->get_name(false, true);
  return name.empty() ? option->get_name() : name.substr(0, name.find(','));
}

void check_command(const CLI::App& command) {
  CommandInputs inputs;
  std::vector<std::pair<std::string, std::string>> outputs, output_folders;  // option, path
  for (const CLI::Option* option : command.get_options()) {
    const auto it = roles().find(option);
    if (it == roles().end()) continue;
    // An option of N values per use ("--emit slurm DIR") names its path in the last of them.
    const std::size_t per_use = option->get_expected_min() > 1 ? static_cast<std::size_t>(option->get_expected_min()) : 1;
    const std::vector<std::string>& values = option->results();
    for (std::size_t v = per_use - 1; v < values.size(); v += per_use) {
      const std::string& value = values[v];
      if (value.empty()) continue;
      switch (it->second) {
        case Role::kReadsFile: inputs.files.push_back(value); break;
        case Role::kReadsFolder: inputs.folders.push_back(value); break;
        case Role::kWrites: outputs.emplace_back(option_name(option), value); break;
        case Role::kWritesFolder: output_folders.emplace_back(option_name(option), value); break;
      }
    }
  }
  for (const auto& [name, folder] : output_folders) refuse_output_over_inputs(folder, name, inputs);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    refuse_output_over_inputs(outputs[i].second, outputs[i].first, inputs);
    for (std::size_t j = 0; j < i; ++j) {  // no two outputs are one file
      refuse_output_over_inputs(outputs[i].second, outputs[i].first, {{outputs[j].second}, {}}, "output of " + outputs[j].first);
    }
  }
  for (const CLI::App* sub : command.get_subcommands()) check_command(*sub);
}

}  // namespace

CLI::Option* reads(CLI::Option* option) { return tag(option, Role::kReadsFile); }
CLI::Option* reads_folder(CLI::Option* option) { return tag(option, Role::kReadsFolder); }
CLI::Option* writes(CLI::Option* option) { return tag(option, Role::kWrites); }
CLI::Option* writes_folder(CLI::Option* option) { return tag(option, Role::kWritesFolder); }

void check_outputs_against_inputs(const CLI::App& app) {
  for (const CLI::App* command : app.get_subcommands()) check_command(*command);
}

}  // namespace steadymap::cli
